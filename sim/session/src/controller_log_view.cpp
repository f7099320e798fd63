// Parsing of handctl's log lines (firmware/src/log_format.cpp); see the header.
#include "sim/controller_log_view.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "planner/core/pose.hpp"

namespace sim {

namespace {

std::optional<firmware::InteractionState> interaction_state_named(std::string_view name) {
  for (const firmware::InteractionState state :
       {firmware::InteractionState::approach, firmware::InteractionState::preshape,
        firmware::InteractionState::closing, firmware::InteractionState::holding}) {
    if (firmware::to_string(state) == name) {
      return state;
    }
  }
  return std::nullopt;
}

// "name=value" -> value; a bare number passes through.
std::string_view value_of(std::string_view token) {
  const std::size_t equals = token.find('=');
  return equals == std::string_view::npos ? token : token.substr(equals + 1);
}

bool read_numbers(std::istringstream& in, std::array<double, 3>& numbers) {
  for (double& number : numbers) {
    std::string token;
    if (!(in >> token)) {
      return false;
    }
    const std::string text(value_of(token));
    std::size_t used = 0;
    try {
      number = std::stod(text, &used);
    } catch (const std::exception&) {
      return false;
    }
    if (used != text.size() || !std::isfinite(number)) {
      return false;
    }
  }
  return true;
}

}  // namespace

void ControllerLogView::read_line(std::string_view line) {
  constexpr std::string_view kPrefix = "log ";
  if (line.substr(0, kPrefix.size()) != kPrefix) {
    return;
  }
  std::istringstream in{std::string(line.substr(kPrefix.size()))};
  double time_s = 0.0;
  std::string event;
  if (!(in >> time_s >> event)) {
    return;
  }
  if (event == "lifecycle_transition" || event == "interaction_transition") {
    std::string from;
    std::string arrow;
    std::string to;
    if (!(in >> from >> arrow >> to) || arrow != "->") {
      ++malformed_;
      return;
    }
    if (event == "lifecycle_transition") {
      armed_ = to == "armed";
      ever_armed_ = ever_armed_ || armed_;
    } else if (const auto state = interaction_state_named(to)) {
      state_ = *state;
    } else {
      ++malformed_;
    }
    return;
  }
  const bool grasp_record = event == "solution_selected" || event == "selected_grasp_position" ||
                            event == "selected_grasp_rotation" || event == "selected_grasp_dof";
  if (!grasp_record) {
    return;
  }
  std::array<double, 3> numbers{};
  if (!read_numbers(in, numbers)) {
    ++malformed_;
    pending_open_ = false;
    return;
  }
  if (event == "solution_selected") {
    // The id goes into an integer: only whole numbers it can hold exactly.
    constexpr double kLargestExactId = 9007199254740992.0;  // 2^53
    if (!(numbers[0] >= 0.0 && numbers[0] <= kLargestExactId) ||
        numbers[0] != std::floor(numbers[0])) {
      ++malformed_;
      pending_open_ = false;
      return;
    }
    // A new grasp starts; the one shown stays until this one is complete.
    pending_ = planner::online::GraspSolution{};
    pending_.solution_id = static_cast<std::uint64_t>(numbers[0]);
    pending_.epsilon = numbers[2];
    pending_.dof_count = dof_count_;
    pending_open_ = true;
    pending_position_ = false;
    pending_rotation_ = false;
    pending_dofs_ = 0;
    return;
  }
  if (!pending_open_) {
    ++malformed_;  // a grasp record without its solution_selected
    return;
  }
  planner::Pose X_ObjectHand = planner::from_row_major(pending_.X_ObjectHand);
  if (event == "selected_grasp_position") {
    X_ObjectHand.translation() = planner::Vector3(numbers[0], numbers[1], numbers[2]);
    pending_position_ = true;
  } else if (event == "selected_grasp_rotation") {
    const planner::Vector3 rotation_vector(numbers[0], numbers[1], numbers[2]);
    const double angle = rotation_vector.norm();
    if (!std::isfinite(angle)) {  // each part finite, the length not
      ++malformed_;
      pending_open_ = false;
      return;
    }
    X_ObjectHand.linear() =
        angle > 0.0 ? Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix()
                    : planner::Matrix3::Identity();
    pending_rotation_ = true;
  } else {
    const double index = numbers[0];
    if (!(index >= 0.0) || index >= static_cast<double>(dof_count_) ||
        index >= static_cast<double>(planner::online::kMaxSolutionDofs)) {
      ++malformed_;
      return;
    }
    const auto dof = static_cast<std::size_t>(index);
    pending_.pregrasp_dofs_rad[dof] = numbers[1];
    pending_.closed_dofs_rad[dof] = numbers[2];
    ++pending_dofs_;
  }
  pending_.X_ObjectHand = planner::to_row_major(X_ObjectHand);
  if (pending_position_ && pending_rotation_ && pending_dofs_ >= dof_count_) {
    selected_ = pending_;
    pending_open_ = false;
  }
}

}  // namespace sim
