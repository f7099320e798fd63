// The on-line planner as the controller builds it from its configuration:
// the hand model (hand.model: a built-in name or a hand description path),
// the object (object.mesh: a built-in name, whose support obstacles come with
// it, or a mesh file scaled by object.scale) and planner/online's
// OnlineGraspPlanner, wired to the two latest-value boxes the RT loop uses.
// The planner starts no threads: start() hands it an executor (the firmware's
// thread table). Configuration time only, except the counters.
// planner_config_for() is the one mapping of the configuration into
// planner/online's configuration (handctl and handsim both build through it).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "firmware/control_loop.hpp"
#include "firmware/controller_config.hpp"
#include "firmware/planner_service.hpp"
#include "hal/clock.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/online/executor.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/planner_counters.hpp"

namespace firmware {

// The planner reads time from the controller's hal::Clock, so its snapshot
// heartbeats are on the RT loop's time line (the planner-stall watchdog).
class HalMonotonicClock final : public planner::MonotonicClock {
 public:
  explicit HalMonotonicClock(const hal::Clock& clock) noexcept : clock_(clock) {}
  std::int64_t now_ns() const noexcept override { return clock_.now_ns(); }

 private:
  const hal::Clock& clock_;
};

// Where the RT loop reads the planner's snapshots: straight from the
// planner's box, or (relayed) from a second box that relay_newest() fills
// from the planner's, so a simulator's user sees exactly the snapshot the
// loop selects from, and lockstep can delay a slice's results.
enum class SnapshotRouting : std::uint8_t { direct, relayed };

// The on-line planner's configuration from the controller's.
planner::online::OnlineGraspPlannerConfig planner_config_for(const ControllerConfig& config);

struct PlannerCounters {
  std::uint64_t stage1_evaluations = 0;  // hand placements checked by the annealing
  planner::online::PlannerCountersSnapshot pipeline;
};

class ControllerPlanner final : public PlannerService {
 public:
  // Loads the models and allocates the planner (about a second: distance
  // fields). nullptr with `error` naming the key and the problem.
  static std::unique_ptr<ControllerPlanner> build(
      const ControllerConfig& config, const hal::Clock& clock, std::string& error,
      SnapshotRouting routing = SnapshotRouting::direct);
  ~ControllerPlanner() override;
  ControllerPlanner(const ControllerPlanner&) = delete;
  ControllerPlanner& operator=(const ControllerPlanner&) = delete;

  HandPoseBox& hand_box() noexcept override { return *hand_box_; }
  // What the RT loop reads (the relay's box when relayed).
  SnapshotBox& snapshot_box() noexcept override { return loop_box_ ? *loop_box_ : *snapshot_box_; }
  // Stage 1 and the testers on `executor`; stop() returns within one stage-1
  // batch plus one closing check. Lockstep (planner.lockstep set): starts
  // nothing, the caller runs run_deterministic_slice().
  bool start(planner::online::Executor& executor) override;
  planner::online::EigengraspBasis eigengrasp_basis() const override {
    return planner::online::eigengrasp_basis_of(*hand_);
  }

  // Lockstep only: one slice of fixed work on the calling thread.
  void run_deterministic_slice() noexcept;
  bool lockstep() const noexcept { return lockstep_; }
  // Relayed only, one thread: copies the planner's newest snapshot into
  // `seen` and the loop's box if it is newer than `seen`; true if it was.
  // \note real-time safe
  bool relay_newest(planner::online::SolutionSnapshot& seen) noexcept;
  // The two halves of relay_newest(), for a simulator that injects faults
  // between the planner and the loop: the newest snapshot into `seen` if it
  // is newer (true), and any snapshot into the loop's box.
  // \note real-time safe
  bool take_newest(planner::online::SolutionSnapshot& seen) noexcept;
  void relay_to_loop(const planner::online::SolutionSnapshot& snapshot) noexcept;
  void stop() noexcept override;
  bool running() const noexcept;

  // Any thread.
  PlannerCounters counters() const noexcept;
  std::size_t tester_count() const noexcept { return tester_count_; }
  const planner::models::HandModel& hand() const noexcept { return *hand_; }
  const planner::models::ObjectModel& object() const noexcept { return *object_; }

 private:
  explicit ControllerPlanner(const hal::Clock& clock);

  HalMonotonicClock clock_;
  std::unique_ptr<HandPoseBox> hand_box_;
  std::unique_ptr<SnapshotBox> snapshot_box_;  // the planner writes
  std::unique_ptr<SnapshotBox> loop_box_;      // relayed: the loop reads
  bool lockstep_ = false;
  std::unique_ptr<planner::models::HandModel> hand_;
  std::unique_ptr<planner::models::ObjectModel> object_;
  std::unique_ptr<planner::online::OnlineGraspPlanner> planner_;
  std::size_t tester_count_ = 0;
};

}  // namespace firmware
