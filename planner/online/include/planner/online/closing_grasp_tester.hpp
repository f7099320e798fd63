// Stage 2 for the on-line planner: a closing::GraspCheck behind the
// GraspTester interface, built on the tester's own thread (it owns ODE data).
//
// Local refinement (this project's addition, off by default): a candidate
// that closes to force closure with epsilon under the threshold is close to
// a solution, so the tester can re-close up to `attempts` perturbed copies
// of it and report the first one accepted instead. On the hard bench
// approaches a perturbed near-miss passes about 4x as often as a fresh
// candidate (commit 27f0a9d), but over the whole bench the grasps it finds
// hold the lift test less often (25 of 38 against 71 of 90; overall 0.75
// against 0.82 without it) for 1-2 more of 96 runs solved within 1 s, so it
// is off until it can pick sturdier grasps. The reference's GuidedPlanner
// does this kind of local search around its seeds, in stage 1.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/stage_interfaces.hpp"

namespace planner::online {

struct GraspRefinementConfig {
  // Perturbed re-closings per force-closure candidate under the threshold;
  // 0 = off (default; 6 was the measured setting). Each is one more bounded
  // closing, so a test can take up to attempts + 1 closings (and stop()
  // waits for them).
  std::size_t attempts = 0;
  // Uniform perturbations: a turn about a random axis through the hand's
  // approach point, a shift of +-max_shift_m along each of the two axes
  // across the approach, each DOF (clamped to its limits). Small enough
  // that the grasp stays where the user aims (the ranking's distance unit
  // is 45 deg / 50 mm).
  double max_rotation_rad = 0.0872664626;  // 5 deg
  double max_shift_m = 0.005;
  double max_dof_change_rad = 0.15;
};

// The hold check (issue 15: the pre-shape shown is a grasp that holds): the
// planner asks for it on the best-ranked solution not yet checked
// (OnlinePlannerConfig::hold_check), and the tester lift-tests it
// (closing::LiftTest, the physics the simulator judges a session's grasp
// by) on its own thread. One lift test takes a median 0.14 s of CPU on the
// bench machine (9-700 ms over lift_diagnostic's 42 Barrett grasps, dddb4fa) against
// ~0.3 ms per closing, so it is run only on grasps about to be shown, never
// on every accepted one.
struct HoldCheckConfig {
  bool enabled = false;  // off in the library; the firmware turns it on (planner.hold_check)
  closing::LiftTestConfig lift{};
};

// The candidate perturbed as above, drawn from the splitmix64 stream
// `random_state`: the hand pose into X_ObjectHand, the DOFs into dofs_rad
// (candidate.dof_count of them). Allocation-free.
void perturb_candidate(const models::HandModel& hand, const CandidatePreGrasp& candidate,
                       const GraspRefinementConfig& refinement, std::uint64_t& random_state,
                       Pose& X_ObjectHand, std::array<double, kMaxSolutionDofs>& dofs_rad) noexcept;

class ClosingGraspTester final : public GraspTester {
 public:
  // References must outlive this object; clock bounds each closing's time.
  ClosingGraspTester(const models::HandModel& hand, const models::ObjectModel& object,
                     const closing::ClearanceField& clearance,
                     const closing::LinkSurfaceSamples& samples,
                     const closing::GraspCheckConfig& config, const MonotonicClock& clock,
                     const GraspRefinementConfig& refinement = {},
                     const HoldCheckConfig& hold_check = {});
  ~ClosingGraspTester() override;

  bool begin_thread() noexcept override;
  void end_thread() noexcept override;
  bool test(const CandidatePreGrasp& candidate, TestedGrasp& result) noexcept override;
  // The lift test of HoldCheckConfig; with the check off, every grasp holds.
  bool check_hold(TestedGrasp& grasp) noexcept override;

  // Between begin_thread() and end_thread(), on that thread.
  closing::GraspCheck* check() noexcept { return check_.get(); }

 private:
  // Closes from (X_ObjectHand, dofs) and fills `result`; returns accepted.
  bool close_and_record(const Pose& X_ObjectHand, std::span<const double> pregrasp_dofs_rad,
                        TestedGrasp& result) noexcept;

  const models::HandModel& hand_;
  const models::ObjectModel& object_;
  const closing::ClearanceField& clearance_;
  const closing::LinkSurfaceSamples& samples_;
  closing::GraspCheckConfig config_;
  const MonotonicClock& clock_;
  GraspRefinementConfig refinement_;
  HoldCheckConfig hold_check_;
  std::unique_ptr<models::OdeThreadScope> ode_;
  std::unique_ptr<closing::GraspCheck> check_;
  std::unique_ptr<closing::LiftTest> lift_test_;  // hold check on: built on the thread
  TestedGrasp refinement_scratch_{};              // a refinement attempt (TestedGrasp is ~2 kB)
};

}  // namespace planner::online
