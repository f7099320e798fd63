// The shared pieces of the HTML reports' data; see the header.
#include "planner/report/report_data.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "planner/report/report_page.hpp"
#include "planner/report/scene_geometry.hpp"

namespace planner::report {

namespace {

using nlohmann::json;

json mesh_json(const std::string& name, const planner::models::TriangleMesh& mesh) {
  json positions = json::array();
  for (const planner::Vector3& v : mesh.vertices_m) {
    positions.push_back(rounded(v.x()));
    positions.push_back(rounded(v.y()));
    positions.push_back(rounded(v.z()));
  }
  json indices = json::array();
  for (const auto& t : mesh.triangles) {
    indices.push_back(t[0]);
    indices.push_back(t[1]);
    indices.push_back(t[2]);
  }
  return {{"name", name}, {"positions", std::move(positions)}, {"indices", std::move(indices)}};
}

// JSON inside a <script> element: "</" would end it early (in a string of
// the summary or a name), so it is written "<\/", which JSON reads back as
// the same two characters.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += '\\';
    }
  }
  return out;
}

std::string no_page(const std::string& path) {
  return path + ": this build has no HTML report page (built with HAND_HTML_REPORT=OFF)";
}

}  // namespace

double rounded(double value, double step) {
  // Divided by the step's whole reciprocal (10^4, not multiplied by 1e-4),
  // so the result is the double nearest the decimal and prints short.
  return std::round(value / step) / std::round(1.0 / step);
}

json scene_json(const planner::models::HandModel& hand,
                const planner::models::ObjectModel& object) {
  json obstacles = json::array();
  for (const auto& obstacle : object.obstacles) {
    obstacles.push_back(mesh_json(obstacle.name, obstacle_triangles(obstacle)));
  }
  json links = json::array();
  for (const auto& link : hand.links()) {
    links.push_back(mesh_json(link.name, link_triangles(link)));
  }
  return {{"object", mesh_json(object.name, object.mesh)},
          {"obstacles", std::move(obstacles)},
          {"links", std::move(links)}};
}

LinkPoser::LinkPoser(const planner::models::HandModel& hand)
    : hand_(hand),
      joints_(hand.joint_count(), 0.0),
      X_(hand.link_count(), planner::Pose::Identity()) {}

bool LinkPoser::pose(const planner::Pose& X_ObjectHand, std::span<const double> dofs_rad,
                     std::span<const double> breakaway_at_rad) {
  return hand_.dofs_to_joints(dofs_rad, breakaway_at_rad, joints_) &&
         hand_.forward_kinematics_joints(joints_, X_ObjectHand, X_);
}

bool LinkPoser::append(const planner::Pose& X_ObjectHand, std::span<const double> dofs_rad,
                       std::span<const double> breakaway_at_rad, json& out) {
  if (!pose(X_ObjectHand, dofs_rad, breakaway_at_rad)) {
    return false;
  }
  for (const planner::Pose& X : X_) {
    const Eigen::Quaterniond q(X.rotation());
    for (const double v : {X.translation().x(), X.translation().y(), X.translation().z()}) {
      out.push_back(rounded(v));
    }
    for (const double v : {q.x(), q.y(), q.z(), q.w()}) {
      out.push_back(rounded(v));
    }
  }
  return true;
}

json contact_json(const planner::Vector3& position_m, const planner::Vector3& normal,
                  double friction, const std::string& link) {
  return {
      {"position_m", {rounded(position_m.x()), rounded(position_m.y()), rounded(position_m.z())}},
      {"normal", {rounded(normal.x()), rounded(normal.y()), rounded(normal.z())}},
      {"friction", rounded(friction, 1e-3)},
      {"link", link}};
}

bool check_page_path(const std::string& path) {
  if (report_page_template().empty()) {
    throw std::invalid_argument(no_page(path));
  }
  const bool existed = std::filesystem::exists(path);
  std::FILE* file = std::fopen(path.c_str(), "ab");  // creates it, keeps what is there
  if (file == nullptr) {
    throw std::invalid_argument(path + ": cannot write the HTML report here");
  }
  std::fclose(file);
  return !existed;
}

void write_page(const std::string& path, const json& data) {
  const std::string_view page = report_page_template();
  const std::size_t at = page.find(kSessionDataPlaceholder);
  if (page.empty() || at == std::string_view::npos) {
    throw std::runtime_error(no_page(path));
  }
  const std::string text = script_safe(data.dump());
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error(path + ": cannot write the HTML report");
  }
  const std::string_view before = page.substr(0, at);
  const std::string_view after = page.substr(at + kSessionDataPlaceholder.size());
  const bool written = std::fwrite(before.data(), 1, before.size(), file) == before.size() &&
                       std::fwrite(text.data(), 1, text.size(), file) == text.size() &&
                       std::fwrite(after.data(), 1, after.size(), file) == after.size();
  if (std::fclose(file) != 0 || !written) {
    throw std::runtime_error(path + ": writing the HTML report failed");
  }
}

}  // namespace planner::report
