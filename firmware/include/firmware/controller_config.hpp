// Everything handctl reads from its YAML configuration, already validated
// and in SI units (config_parser.hpp builds it; README "Configuration").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/interaction.hpp"
#include "firmware/posture_channel.hpp"
#include "firmware/safety_envelope.hpp"
#include "firmware/thread_table.hpp"
#include "firmware/wrist_filter.hpp"
#include "firmware/wrist_frame.hpp"

namespace firmware {

struct DofConfig {
  std::string name;
  DofLimits limits;
  double open_rad = 0.0;
  bool opens_with_distance = true;
};

struct TrackerConfig {
  std::string port;
  std::uint32_t baud = 115200;
  std::string format = "position-angles";  // or position-matrix
  double range_in = 36.0;                  // 36 or 72 inch transmitter range
  WristFilterConfig filter;                // tracker.filter.*
};

struct InputConfig {
  std::string device;
  std::string close_key = "KEY_C";
  std::string open_key = "KEY_O";
};

struct WatchdogConfig {
  double tracker_silent_s = 0.100;
  double planner_stall_s = 1.0;
  std::uint32_t max_overruns_per_s = 5;
};

// The on-line planner's share of the configuration (planner.* and object.scale).
struct PlannerSettings {
  std::size_t tester_threads = 1;  // stage-2 closing testers (threads.planner_stage2_tester)
  std::uint64_t seed = 1;
  double slice_s = 0.2;  // wrist pose re-read and solutions re-ranked at most this far apart
  // Testers run their own annealing search while stage 1 has nothing for
  // them (OnlineGraspPlannerConfig::tester_idle_search). Where stage 1 and
  // the testers share one pinned core it only splits that core between two
  // searches; on their own cores it turns the testers' waiting into search.
  bool tester_idle_search = true;
  // Every accepted grasp is lift-tested before it is offered
  // (planner::online::HoldCheckConfig): the pre-shape shown holds in the
  // simulator's physics. false: grasps go out on force closure and epsilon
  // alone (faster to a first solution, about a third of them drop).
  bool hold_check = true;
  double object_scale = 1.0;  // applied to a mesh file (not to a built-in object)
  // Not a configuration key: set by the simulator for lockstep runs. The
  // planner then starts no threads and runs one slice of this fixed work per
  // ControllerPlanner::run_deterministic_slice() (results depend only on
  // the seed, never on machine load).
  struct LockstepWork {
    std::uint32_t stage1_steps_per_slice = 0;
    std::uint32_t tests_per_slice = 0;
  };
  std::optional<LockstepWork> lockstep;
};

// Fault recovery (recovery.*): while the lifecycle is in fault, pressing
// "open" open_presses times within within_s asks for a recovery; the RT loop
// clears the fault and re-arms only if the hand answers again and the
// tracker streams (README "Recovering from a fault").
struct RecoveryConfig {
  static constexpr std::uint32_t kMaxOpenPresses = 8;
  bool enabled = true;
  std::uint32_t open_presses = 3;
  double within_s = 2.0;
};

struct ControllerConfig {
  std::string hand_model;
  // Where built-in hands are found; empty: looked up at run time
  // (planner/models/models_directory.hpp).
  std::string models_dir;
  std::vector<DofConfig> dofs;
  double close_torque_nm = 0.0;
  double max_close_torque_nm = 0.0;
  std::string can_interface;
  TrackerConfig tracker;
  InputConfig input;
  std::string object_mesh;  // a built-in object name or a mesh file path
  PlannerSettings planner;
  MountingTransforms mounting;
  double rate_hz = 500.0;
  WatchdogConfig watchdogs;
  RecoveryConfig recovery;
  InteractionParams interaction;  // dof-dependent fields filled from dofs
  PostureChannelConfig posture_channel;
  ThreadTable threads = kDefaultThreadTable;

  double period_s() const noexcept { return 1.0 / rate_hz; }
  EnvelopeLimits envelope_limits() const noexcept;
  InteractionParams interaction_params() const noexcept;
  // Targets and feedback are plain arrays, so the hand model and the
  // actuator must have hand.dofs' DOFs by name, in its order. Empty when
  // `names` (`whose` DOFs, e.g. "the hand model 'barrett'") are; otherwise
  // the error, naming the key and both orders.
  std::string dof_order_error(std::string_view whose,
                              std::span<const std::string_view> names) const;
};

}  // namespace firmware
