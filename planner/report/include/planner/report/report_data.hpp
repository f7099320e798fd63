// The pieces of an HTML report's data that every report has (the session
// reports, format in firmware/recording_report.hpp; grasp-tool's plan
// report):
// the scene's triangles, link poses, contacts, rounding, and the page itself
// with the data put in. The web side reads them in web/report_data.js.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace planner::report {

inline constexpr const char* kFormat = "hand-report";
inline constexpr int kVersion = 1;

// To a multiple of step, which must be 1/N for a whole N (default 1e-4:
// 0.1 mm, 1e-4 of a unit quaternion; finer than the screen shows), as the
// double nearest that decimal, so json prints it short.
double rounded(double value, double step = 1e-4);

// {object, obstacles, links}: each {name, positions (m), indices}; links in
// their own frame, the rest in the object frame.
nlohmann::json scene_json(const planner::models::HandModel& hand,
                          const planner::models::ObjectModel& object);

// The links' poses of a hand at a posture, as xyz + quaternion xyzw per link.
class LinkPoser {
 public:
  explicit LinkPoser(const planner::models::HandModel& hand);

  // False when the posture does not fit the model (nothing appended).
  bool append(const planner::Pose& X_ObjectHand, std::span<const double> dofs_rad,
              std::span<const double> breakaway_at_rad, nlohmann::json& out);
  bool pose(const planner::Pose& X_ObjectHand, std::span<const double> dofs_rad,
            std::span<const double> breakaway_at_rad);
  std::span<const planner::Pose> link_poses() const noexcept { return X_; }

 private:
  const planner::models::HandModel& hand_;
  std::vector<double> joints_;
  std::vector<planner::Pose> X_;
};

// One contact: position_m, normal (unit, into the object), friction, link.
nlohmann::json contact_json(const planner::Vector3& position_m, const planner::Vector3& normal,
                            double friction, const std::string& link);

// Before a session: throws std::invalid_argument naming the file when this
// build has no report page (HAND_HTML_REPORT=OFF) or the file cannot be
// created, so a long session never runs for a report it cannot write.
// True when it created the file (it did not exist): a caller that then
// writes no page removes it, so no empty page is left behind.
bool check_page_path(const std::string& path);

// Writes the page with data in it. Throws std::runtime_error naming the
// file when it cannot be written, or when this build has no report page
// (HAND_HTML_REPORT=OFF).
void write_page(const std::string& path, const nlohmann::json& data);

}  // namespace planner::report
