// grasp-tool plan --html: the plan as an HTML report (the page of
// planner/report/, kind "plan"): the object, the hand at each solution's closed
// grasp with its contacts and friction cones and its pre-shape as a ghost,
// on a slider over the solutions (in the planner's order), with their ε, wrench-space
// volume and lift-test verdicts plotted by rank, and the JSON report.
//
// Data beyond planner/report/report_data.hpp's common part:
//   start      {links}: the hand open (DOFs at their lower limits) at the
//              planner's wrist pose
//   solutions  [{rank, epsilon, volume (or null), held (or null: no lift
//              test), links (closed), pregrasp_links, contacts}]
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace grasp_tool {

// report: what plan --json prints (its solutions' X_ObjectLink, dofs,
// contacts and lift tests are read from it); summary: the one-line text.
// Throws std::runtime_error naming the file when it cannot be written.
void write_plan_report(const std::string& path, const planner::models::HandModel& hand,
                       const planner::models::ObjectModel& object,
                       const planner::Pose& X_ObjectWrist, const nlohmann::json& report,
                       const std::string& summary, const std::string& mode);

}  // namespace grasp_tool
