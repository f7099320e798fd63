// Where the models folder (hands/, objects/, scenarios/) is, decided at run
// time so an installed handctl finds /usr/share/handctl/models and not the
// build machine's source tree. Order, first folder holding hands/ wins:
//   1. an explicit folder (configuration `models_dir`, a command-line option)
//   2. $HANDCTL_MODELS_DIR
//   3. <folder of the executable>/../share/handctl/models (the installed layout)
//   4. the build tree's models/ (compiled in; host builds and tests)
// An explicit folder that is not a models folder is an error, not skipped:
// the user asked for that one.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace planner::models {

inline constexpr std::string_view kModelsDirEnvironmentVariable = "HANDCTL_MODELS_DIR";

struct ModelsDirectoryCandidate {
  std::string origin;            // "models_dir", "$HANDCTL_MODELS_DIR", "installed", "build tree"
  std::string path;              // empty: this source was not set
  bool explicit_choice = false;  // set but not a models folder: the search stops there
};

struct ModelsDirectorySearch {
  std::optional<std::string> found;  // the chosen folder
  std::vector<ModelsDirectoryCandidate> tried;

  // "no models folder (with hands/) found; tried: models_dir (not set), ..."
  std::string error_message() const;
};

// The candidates in order. Pure: the environment value and the executable's
// path are passed in (empty: not set / not known).
std::vector<ModelsDirectoryCandidate> models_directory_candidates(std::string_view explicit_dir,
                                                                  std::string_view environment_dir,
                                                                  std::string_view executable_path,
                                                                  std::string_view build_tree_dir);

// Walks candidates in order; stops at the first models folder, or at a set
// explicit one that is not (so it is never silently replaced).
ModelsDirectorySearch search_models_directory(
    const std::vector<ModelsDirectoryCandidate>& candidates);

// The search for this process: $HANDCTL_MODELS_DIR, /proc/self/exe and the
// compiled-in build tree folder.
ModelsDirectorySearch find_models_directory(std::string_view explicit_dir = {});

}  // namespace planner::models
