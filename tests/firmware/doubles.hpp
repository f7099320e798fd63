// Test doubles for the controller's ports, each able to inject its faults,
// plus a manual clock for lockstep runs and a Barrett-like configuration.
// Fixed-size storage only, so they do not disturb allocation counts.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "firmware/controller_config.hpp"
#include "firmware/ports/hand_actuator.hpp"
#include "firmware/ports/wrist_tracker.hpp"
#include "hal/clock.hpp"
#include "hal/command_input.hpp"
#include "hal/posture_channel.hpp"
#include "planner/core/pose.hpp"
#include "planner/online/posture_wish.hpp"
#include "planner/online/solution_snapshot.hpp"

namespace firmware_test {

// Time moves only when told to: sleep_until jumps to the deadline, and each
// now_ns() read can add a simulated compute time (to provoke overruns).
class ManualClock final : public hal::Clock {
 public:
  hal::TimeNs now_ns() const noexcept override {
    const hal::TimeNs now = now_ns_;
    now_ns_ += advance_per_read_ns;
    return now;
  }
  hal::Status sleep_until_ns(hal::TimeNs deadline_ns) noexcept override {
    if (deadline_ns > now_ns_) {
      now_ns_ = deadline_ns;
    }
    ++sleeps;
    return hal::Status::ok;
  }
  void set(hal::TimeNs now_ns) noexcept { now_ns_ = now_ns; }

  hal::TimeNs advance_per_read_ns = 0;
  std::uint64_t sleeps = 0;

 private:
  mutable hal::TimeNs now_ns_ = 1'000'000'000;
};

class FakeTracker final : public firmware::WristTracker {
 public:
  // The next poll returns this sample (once).
  void deliver(const hal::WristSample& sample) noexcept {
    pending_ = sample;
    has_pending_ = true;
  }
  // Delivers a sample at position_m with identity rotation.
  void deliver_at(double x_m, double y_m, double z_m, hal::TimeNs time_ns) noexcept {
    hal::WristSample sample;
    sample.time_ns = time_ns;
    sample.position_m = {x_m, y_m, z_m};
    deliver(sample);
  }
  hal::Status poll(hal::WristSample& newest) noexcept override {
    ++polls;
    if (gone) {
      return hal::Status::closed;
    }
    if (!has_pending_) {
      return hal::Status::would_block;
    }
    newest = pending_;
    has_pending_ = false;
    ++counters_.samples;
    return hal::Status::ok;
  }
  firmware::TrackerCounters counters() const noexcept override { return counters_; }

  bool gone = false;  // device unplugged
  std::uint64_t polls = 0;

 private:
  hal::WristSample pending_{};
  bool has_pending_ = false;
  firmware::TrackerCounters counters_{};
};

class FakeCommandInput final : public hal::CommandInput {
 public:
  void press(hal::UserCommand command, hal::TimeNs time_ns) noexcept {
    if (count_ < queue_.size()) {
      queue_[(head_ + count_) % queue_.size()] = {command, time_ns};
      ++count_;
    }
  }
  hal::Status poll(hal::CommandEvent& event) noexcept override {
    if (count_ == 0) {
      return hal::Status::would_block;
    }
    event = queue_[head_];
    head_ = (head_ + 1) % queue_.size();
    --count_;
    return hal::Status::ok;
  }

 private:
  std::array<hal::CommandEvent, 32> queue_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

enum class ActuatorCall : std::uint8_t { position, close, hold, stop };

// Records every command; feedback mirrors the last position targets (an
// ideal servo). Health and send failures are injectable.
class FakeHandActuator final : public firmware::HandActuator {
 public:
  explicit FakeHandActuator(std::size_t dof_count) noexcept : dof_count_(dof_count) {
    feedback_.dof_count = static_cast<std::uint32_t>(dof_count);
  }

  std::size_t dof_count() const noexcept override { return dof_count_; }
  std::string_view dof_name(std::size_t dof) const noexcept override {
    return dof < dof_count_ ? dof_names[dof] : std::string_view{};
  }
  hal::Status set_position_targets(std::span<const double> targets_rad) noexcept override {
    record(ActuatorCall::position);
    for (std::size_t dof = 0; dof < dof_count_ && dof < targets_rad.size(); ++dof) {
      last_targets[dof] = targets_rad[dof];
      feedback_.position_rad[dof] = targets_rad[dof];
    }
    return send_status;
  }
  hal::Status close_with_torque_stop(double torque_limit_nm) noexcept override {
    record(ActuatorCall::close);
    last_torque_nm = torque_limit_nm;
    feedback_.moving = true;
    return send_status;
  }
  hal::Status hold() noexcept override {
    record(ActuatorCall::hold);
    return send_status;
  }
  hal::Status stop() noexcept override {
    record(ActuatorCall::stop);
    return send_status;
  }
  hal::Status read_feedback(firmware::HandFeedback& feedback) noexcept override {
    if (!answering) {
      return hal::Status::would_block;
    }
    feedback = feedback_;
    return hal::Status::ok;
  }
  firmware::ActuatorHealth health() const noexcept override { return health_value; }

  void set_feedback_positions(std::span<const double> positions_rad) noexcept {
    for (std::size_t dof = 0; dof < dof_count_ && dof < positions_rad.size(); ++dof) {
      feedback_.position_rad[dof] = positions_rad[dof];
    }
  }
  void set_moving(bool moving) noexcept { feedback_.moving = moving; }

  std::uint64_t count(ActuatorCall call) const noexcept {
    return counts_[static_cast<std::size_t>(call)];
  }
  std::uint64_t total_calls() const noexcept { return total_; }
  ActuatorCall last_call() const noexcept { return last_call_; }
  void clear_counts() noexcept {
    counts_ = {};
    total_ = 0;
  }

  // barrett_test_config()'s DOFs, unless a test names others.
  std::array<std::string_view, firmware::kMaxHandDofs> dof_names{"spread", "f1", "f2", "f3"};
  firmware::ActuatorHealth health_value = firmware::ActuatorHealth::ok;
  hal::Status send_status = hal::Status::ok;
  bool answering = true;
  std::array<double, firmware::kMaxHandDofs> last_targets{};
  double last_torque_nm = 0.0;

 private:
  void record(ActuatorCall call) noexcept {
    ++counts_[static_cast<std::size_t>(call)];
    ++total_;
    last_call_ = call;
  }

  std::size_t dof_count_;
  firmware::HandFeedback feedback_{};
  std::array<std::uint64_t, 4> counts_{};
  std::uint64_t total_ = 0;
  ActuatorCall last_call_ = ActuatorCall::stop;
};

// Barrett BH8-282 like: spread [0, pi] (does not open with distance) and
// three fingers [0, 140 deg], open at 0.
inline firmware::ControllerConfig barrett_test_config() {
  firmware::ControllerConfig config;
  config.hand_model = "barrett_bh8_282";
  config.can_interface = "vcan0";
  config.tracker.port = "/dev/null";
  config.input.device = "/dev/null";
  config.object_mesh = "mug";
  config.close_torque_nm = 0.4;
  config.max_close_torque_nm = 0.6;
  const double finger_max_rad = 140.0 * 3.14159265358979323846 / 180.0;
  config.dofs.push_back({"spread", {0.0, 3.14159265358979323846, 1.0, 20.0, 0.01}, 0.0, false});
  for (const char* name : {"f1", "f2", "f3"}) {
    config.dofs.push_back({name, {0.0, finger_max_rad, 2.0, 40.0, 0.02}, 0.0, true});
  }
  return config;
}

// The configuration file the package installs (firmware/config/handctl.yaml).
inline const std::string kShippedConfig =
    std::string(HAND_DATA_DIR) + "/../firmware/config/handctl.yaml";

// A hand pose that is a pure translation in the object frame.
inline planner::Pose hand_at(double x_m, double y_m, double z_m) {
  planner::Pose pose = planner::Pose::Identity();
  pose.translation() = planner::Vector3(x_m, y_m, z_m);
  return pose;
}

// A solution whose hand pose is a pure translation in the object frame.
inline planner::online::GraspSolution solution_at(std::uint64_t id, double x_m, double y_m,
                                                  double z_m, double epsilon,
                                                  std::array<double, 4> pregrasp_rad) {
  planner::online::GraspSolution solution;
  solution.solution_id = id;
  solution.dof_count = 4;
  for (std::size_t dof = 0; dof < 4; ++dof) {
    solution.pregrasp_dofs_rad[dof] = pregrasp_rad[dof];
    solution.closed_dofs_rad[dof] = pregrasp_rad[dof] + 0.5;
  }
  solution.X_ObjectHand = planner::to_row_major(hand_at(x_m, y_m, z_m));
  solution.epsilon = epsilon;
  solution.volume = epsilon * 0.1;
  return solution;
}

// A posture channel whose next poll() the test sets: a reading (ok) or a
// status (would_block, closed).
class FakePostureChannel final : public hal::PostureChannelInput {
 public:
  hal::Status poll(hal::PostureChannelReading& reading) noexcept override {
    ++polls;
    if (status == hal::Status::ok) {
      reading = next;
    }
    return status;
  }
  void set(double value_0, hal::TimeNs time_ns) {
    next.values[0] = value_0;
    next.fresh_mask = 1;
    next.time_ns = time_ns;
    status = hal::Status::ok;
  }
  hal::PostureChannelReading next{};
  hal::Status status = hal::Status::would_block;
  std::uint64_t polls = 0;
};

// The Barrett's two eigengrasps: spread (origin 1.13 rad), three fingers together.
inline planner::online::EigengraspBasis barrett_like_basis() {
  planner::online::EigengraspBasis basis;
  basis.dof_count = 4;
  basis.eigengrasp_count = 2;
  basis.origin_rad = {1.13, 0.79, 0.79, 0.79};
  basis.direction[0] = {1, 0, 0, 0};
  const double third = 1.0 / std::sqrt(3.0);
  basis.direction[1] = {0, third, third, third};
  basis.min_amplitude = {-1.13, -1.37};
  basis.max_amplitude = {2.01, 2.86};
  return basis;
}

}  // namespace firmware_test
