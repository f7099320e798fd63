// Resolves ROS-style `package://<package>/<path>` URIs through a list of
// directories that contain packages (like ROS_PACKAGE_PATH).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace planner::models {

class PackagePath {
 public:
  PackagePath() = default;
  explicit PackagePath(std::vector<std::string> roots) : roots_(std::move(roots)) {}

  // hands/ of the models folder found at run time (models_directory.hpp:
  // explicit_models_dir, $HANDCTL_MODELS_DIR, installed, build tree), then
  // each entry of $HAND_PACKAGE_PATH (colon separated).
  static PackagePath default_path(std::string_view explicit_models_dir = {});

  void add_root(std::string root) { roots_.push_back(std::move(root)); }
  const std::vector<std::string>& roots() const noexcept { return roots_; }

  // Empty unless default_path found no models folder: then why, naming every
  // place tried (for the error of a built-in hand that cannot be found).
  const std::string& models_problem() const noexcept { return models_problem_; }

  // package:// URIs searched in the roots; file:// stripped; other paths
  // taken relative to base_directory. Empty when a package file is not found.
  std::optional<std::string> resolve(const std::string& uri,
                                     const std::string& base_directory) const;

 private:
  std::vector<std::string> roots_;
  std::string models_problem_;
};

}  // namespace planner::models
