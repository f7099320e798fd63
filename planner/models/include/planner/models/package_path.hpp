// Resolves ROS-style `package://<package>/<path>` URIs through a list of
// directories that contain packages (like ROS_PACKAGE_PATH).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace planner::models {

class PackagePath {
 public:
  PackagePath() = default;
  explicit PackagePath(std::vector<std::string> roots) : roots_(std::move(roots)) {}

  // The project's models folder, then each entry of $HAND_PACKAGE_PATH
  // (colon separated).
  static PackagePath default_path();

  void add_root(std::string root) { roots_.push_back(std::move(root)); }
  const std::vector<std::string>& roots() const noexcept { return roots_; }

  // package:// URIs searched in the roots; file:// stripped; other paths
  // taken relative to base_directory. Empty when a package file is not found.
  std::optional<std::string> resolve(const std::string& uri,
                                     const std::string& base_directory) const;

 private:
  std::vector<std::string> roots_;
};

}  // namespace planner::models
