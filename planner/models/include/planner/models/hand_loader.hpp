// Loads hands: a URDF (kinematics, collision geometry, mimic joints) plus a
// YAML hand description (DOFs and couplings, eigengrasps, virtual contacts,
// palm and approach frame, materials). Load time only: throws
// std::runtime_error naming the file, the place and the problem; a bad
// hand description throws the checked YAML reader's planner::yaml::Error
// (a std::runtime_error), "barrett.yaml:12: key 'dofs[1].limits': problem".
// The approach frame is a pose in the project's one syntax,
// {xyz: [..], rpy: [..]} (planner/yaml/checked_yaml.hpp).
#pragma once

#include <string>
#include <vector>

#include "planner/models/hand_model.hpp"
#include "planner/models/package_path.hpp"

namespace planner::models {

// The hands shipped in models/hands/: barrett, human, dlr, robonaut.
std::vector<std::string> builtin_hand_names();

// A built-in name, a path to a hand description (.yaml) or a bare URDF
// (.urdf: one rigid DOF per independent movable joint, mimics followed, no
// eigengrasps or virtual contacts).
HandModel load_hand(const std::string& name_or_path,
                    const PackagePath& packages = PackagePath::default_path());

HandModel load_hand_description(const std::string& yaml_path, const PackagePath& packages);
HandModel load_hand_urdf(const std::string& urdf_path, const PackagePath& packages);

}  // namespace planner::models
