// What passes between the simulated motors of a hand without a CAN model and
// the firmware's HandActuator port over them: the newest command (RT loop ->
// motors) and the newest joint state (motors -> RT loop), each a lock-free
// latest-value box, so the motors may step on the RT thread (lockstep) or on
// a thread of their own (realtime) without locks.
#pragma once

#include <array>
#include <cstdint>

#include "firmware/hand_limits.hpp"
#include "hal/clock.hpp"
#include "planner/core/latest_value_box.hpp"

namespace sim {

enum class MotorMode : std::uint8_t {
  idle,      // motors off: the joints stay where they are
  position,  // track targets_rad at the motors' speed
  close,     // close every DOF at the model's closing velocity until it touches
  hold,      // keep the present posture
};

struct MotorCommand {
  MotorMode mode = MotorMode::idle;
  std::uint32_t dof_count = 0;
  std::array<double, firmware::kMaxHandDofs> targets_rad{};
  std::uint64_t sequence = 0;
};

struct MotorState {
  MotorMode mode = MotorMode::idle;
  std::uint32_t dof_count = 0;
  std::array<double, firmware::kMaxHandDofs> position_rad{};
  bool moving = false;
  hal::TimeNs time_ns = 0;
  std::uint64_t sequence = 0;
};

struct MotorHandLink {
  planner::LatestValueBox<MotorCommand> commands;  // actuator writes, motors read
  planner::LatestValueBox<MotorState> state;       // motors write, actuator reads
};

}  // namespace sim
