// The replay file of a session: one JSON object per line with the time (s
// from arming), the true wrist (hand) pose in the object frame (row-major
// 4x4), the hand's joint angles (model DOFs), the controller's interaction
// and lifecycle state and the grasp it is following (id, epsilon, pose).
// Written on the runner thread, never from the RT cycle.
#pragma once

#include <cstdio>
#include <span>
#include <string>

#include "firmware/lifecycle.hpp"
#include "firmware/telemetry.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace sim {

class ReplayWriter {
 public:
  // Empty path: writes nothing. Throws std::runtime_error if the file cannot be opened.
  explicit ReplayWriter(const std::string& path);
  ~ReplayWriter();
  ReplayWriter(const ReplayWriter&) = delete;
  ReplayWriter& operator=(const ReplayWriter&) = delete;

  bool is_open() const noexcept { return file_ != nullptr; }
  void write(double time_s, const planner::Pose& X_ObjectHand, std::span<const double> dofs_rad,
             const firmware::ControlTelemetry& telemetry, firmware::LifecycleState lifecycle,
             const planner::online::GraspSolution* followed);

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace sim
