// What the controller needs from a planner: the two latest-value boxes the RT
// loop shares with it and a way to start its threads on an executor and stop
// them. ControllerPlanner (the real on-line planner) implements it; tests can
// run the same controller composition over planner/online's pipeline with
// scripted stages.
#pragma once

#include "firmware/control_loop.hpp"
#include "planner/online/executor.hpp"
#include "planner/online/posture_wish.hpp"

namespace firmware {

class PlannerService {
 public:
  virtual ~PlannerService() = default;
  // The RT loop writes the hand pose here and reads the snapshots there.
  virtual HandPoseBox& hand_box() noexcept = 0;
  virtual SnapshotBox& snapshot_box() noexcept = 0;
  // The hand's eigengrasps, for the posture channels (empty: none).
  virtual planner::online::EigengraspBasis eigengrasp_basis() const { return {}; }
  // Control thread. False: a thread could not start (nothing left running).
  virtual bool start(planner::online::Executor& executor) = 0;
  // Control thread. Stops and joins the planner threads; bounded; idempotent.
  virtual void stop() noexcept = 0;
};

}  // namespace firmware
