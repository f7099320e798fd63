// The plan's HTML report; see the header.
#include "plan_report.hpp"

#include <array>
#include <stdexcept>
#include <vector>

#include "planner/report/report_data.hpp"

namespace grasp_tool {

namespace {

using nlohmann::json;
using planner::report::rounded;

// The solution's links at its closed grasp, from the report's row-major poses.
json closed_links(const planner::models::HandModel& hand, const json& solution) {
  json out = json::array();
  for (const auto& link : hand.links()) {
    const planner::Pose X = planner::from_row_major(
        solution.at("X_ObjectLink").at(link.name).get<std::array<double, 16>>());
    const Eigen::Quaterniond q(X.rotation());
    for (const double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.x(),
                           q.y(), q.z(), q.w()}) {
      out.push_back(rounded(v));
    }
  }
  return out;
}

json solution_json(const planner::models::HandModel& hand, planner::report::LinkPoser& poser,
                   const json& solution, std::size_t rank) {
  const std::vector<double> pregrasp = solution.at("pregrasp_dofs").get<std::vector<double>>();
  const std::vector<double> engaged(pregrasp.size(), std::nan(""));
  json pregrasp_links = json::array();
  const planner::Pose X_ObjectHand =
      planner::from_row_major(solution.at("X_ObjectHand").get<std::array<double, 16>>());
  if (!poser.append(X_ObjectHand, pregrasp, engaged, pregrasp_links)) {
    throw std::runtime_error("a solution's pre-shape does not fit the hand model");
  }
  json contacts = json::array();
  for (const json& c : solution.at("contacts")) {
    const auto p = c.at("position_m").get<std::array<double, 3>>();
    const auto n = c.at("normal").get<std::array<double, 3>>();
    const auto link = c.at("link").get<std::size_t>();
    contacts.push_back(planner::report::contact_json(
        planner::Vector3(p[0], p[1], p[2]), planner::Vector3(n[0], n[1], n[2]),
        c.at("friction").get<double>(), link < hand.link_count() ? hand.links()[link].name : ""));
  }
  const json* lift = solution.contains("lift_test") ? &solution.at("lift_test") : nullptr;
  return {{"rank", rank},
          {"epsilon", solution.at("epsilon")},
          {"volume", solution.at("volume")},
          {"held", lift != nullptr ? lift->at("held") : json(nullptr)},
          {"links", closed_links(hand, solution)},
          {"pregrasp_links", std::move(pregrasp_links)},
          {"contacts", std::move(contacts)}};
}

}  // namespace

void write_plan_report(const std::string& path, const planner::models::HandModel& hand,
                       const planner::models::ObjectModel& object,
                       const planner::Pose& X_ObjectWrist, const json& report,
                       const std::string& summary, const std::string& mode) {
  planner::report::LinkPoser poser(hand);
  std::vector<double> open;
  for (const auto& dof : hand.dofs()) {
    open.push_back(dof.lower);
  }
  const std::vector<double> engaged(open.size(), std::nan(""));
  json start_links = json::array();
  if (!poser.append(X_ObjectWrist, open, engaged, start_links)) {
    throw std::runtime_error("the hand's open posture does not fit its model");
  }
  json solutions = json::array();
  std::size_t rank = 0;
  for (const json& solution : report.at("solutions")) {
    solutions.push_back(solution_json(hand, poser, solution, rank++));
  }
  const json data = {{"format", planner::report::kFormat},
                     {"version", planner::report::kVersion},
                     {"kind", "plan"},
                     {"session",
                      {{"scenario", "grasp-tool plan"},
                       {"hand", hand.name()},
                       {"object", object.name},
                       {"mode", mode}}},
                     {"summary", {{"text", summary}, {"report", report}}},
                     {"scene", planner::report::scene_json(hand, object)},
                     {"start", {{"links", std::move(start_links)}}},
                     {"solutions", std::move(solutions)}};
  planner::report::write_page(path, data);
}

}  // namespace grasp_tool
