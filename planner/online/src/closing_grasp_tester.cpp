// GraspTester over closing::GraspCheck (see closing_grasp_tester.hpp).
#include "planner/online/closing_grasp_tester.hpp"

#include <algorithm>

namespace planner::online {

namespace {

ClosingStatus to_online(closing::ClosingStatus status) noexcept {
  switch (status) {
    case closing::ClosingStatus::converged:
      return ClosingStatus::kConverged;
    case closing::ClosingStatus::step_cap_reached:
      return ClosingStatus::kStepCapReached;
    case closing::ClosingStatus::time_budget_reached:
      return ClosingStatus::kTimeBudgetReached;
    case closing::ClosingStatus::invalid_start:
      return ClosingStatus::kInvalidStart;
  }
  return ClosingStatus::kInvalidStart;
}

}  // namespace

ClosingGraspTester::ClosingGraspTester(const models::HandModel& hand,
                                       const models::ObjectModel& object,
                                       const closing::ClearanceField& clearance,
                                       const closing::LinkSurfaceSamples& samples,
                                       const closing::GraspCheckConfig& config,
                                       const MonotonicClock& clock)
    : hand_(hand),
      object_(object),
      clearance_(clearance),
      samples_(samples),
      config_(config),
      clock_(clock) {}

ClosingGraspTester::~ClosingGraspTester() = default;

bool ClosingGraspTester::begin_thread() noexcept {
  try {
    ode_ = std::make_unique<models::OdeThreadScope>();
    check_ = std::make_unique<closing::GraspCheck>(hand_, object_, clearance_, samples_, config_,
                                                   &clock_);
    return true;
  } catch (...) {
    check_.reset();
    ode_.reset();
    return false;
  }
}

void ClosingGraspTester::end_thread() noexcept {
  check_.reset();
  ode_.reset();
}

bool ClosingGraspTester::test(const CandidatePreGrasp& candidate, TestedGrasp& result) noexcept {
  if (!check_) {
    result.closing_status = ClosingStatus::kInvalidStart;
    return false;
  }
  const std::span<const double> pregrasp(candidate.dofs_rad.data(), candidate.dof_count);
  const closing::GraspCheckResult& checked = check_->check(candidate.X_ObjectHand(), pregrasp);
  const closing::ClosingResult& closed = check_->closing();
  GraspSolution& solution = result.solution;
  solution.dof_count = candidate.dof_count;
  solution.pregrasp_dofs_rad = candidate.dofs_rad;
  std::copy_n(closed.dofs.begin(), candidate.dof_count, solution.closed_dofs_rad.begin());
  std::copy_n(closed.breakaway_at.begin(), candidate.dof_count, result.breakaway_at.begin());
  solution.X_ObjectHand = to_row_major(closed.X_ObjectHand);
  solution.epsilon = checked.quality.epsilon;
  solution.volume = checked.quality.volume;
  result.closing_status = to_online(closed.status);
  result.force_closure = checked.force_closure;
  const std::span<const closing::ContactRecord> contacts = check_->contacts();
  result.contact_count =
      static_cast<std::uint32_t>(std::min(contacts.size(), result.contacts.size()));
  for (std::size_t i = 0; i < result.contact_count; ++i) {
    const closing::ContactRecord& from = contacts[i];
    GraspContactRecord& to = result.contacts[i];
    to.position_m = {from.position_m.x(), from.position_m.y(), from.position_m.z()};
    to.normal = {from.normal.x(), from.normal.y(), from.normal.z()};
    to.link_index = from.link;
    to.penetration_m = from.penetration_m;
    to.friction_coefficient = from.friction;
    to.soft = from.soft;
  }
  return checked.accepted;
}

}  // namespace planner::online
