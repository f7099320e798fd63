// Stage 2 for the on-line planner: a closing::GraspCheck behind the
// GraspTester interface, built on the tester's own thread (it owns ODE data).
#pragma once

#include <memory>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/stage_interfaces.hpp"

namespace planner::online {

class ClosingGraspTester final : public GraspTester {
 public:
  // References must outlive this object; clock bounds each closing's time.
  ClosingGraspTester(const models::HandModel& hand, const models::ObjectModel& object,
                     const closing::ClearanceField& clearance,
                     const closing::LinkSurfaceSamples& samples,
                     const closing::GraspCheckConfig& config, const MonotonicClock& clock);
  ~ClosingGraspTester() override;

  bool begin_thread() noexcept override;
  void end_thread() noexcept override;
  bool test(const CandidatePreGrasp& candidate, TestedGrasp& result) noexcept override;

  // Between begin_thread() and end_thread(), on that thread.
  closing::GraspCheck* check() noexcept { return check_.get(); }

 private:
  const models::HandModel& hand_;
  const models::ObjectModel& object_;
  const closing::ClearanceField& clearance_;
  const closing::LinkSurfaceSamples& samples_;
  closing::GraspCheckConfig config_;
  const MonotonicClock& clock_;
  std::unique_ptr<models::OdeThreadScope> ode_;
  std::unique_ptr<closing::GraspCheck> check_;
};

}  // namespace planner::online
