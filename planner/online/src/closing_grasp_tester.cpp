// GraspTester over closing::GraspCheck (see closing_grasp_tester.hpp).
#include "planner/online/closing_grasp_tester.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planner/search/random.hpp"

namespace planner::online {

namespace {

// splitmix64: a perturbation stream from the candidate's id, so a test is
// reproducible (deterministic mode) and allocation-free.
std::uint64_t next_random(std::uint64_t& state) noexcept {
  return search::splitmix64_next(state);
}

// Uniform in [-1, 1).
double symmetric_random(std::uint64_t& state) noexcept {
  return 2.0 * (static_cast<double>(next_random(state) >> 11) * 0x1.0p-53) - 1.0;
}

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

void perturb_candidate(const models::HandModel& hand, const CandidatePreGrasp& candidate,
                       const GraspRefinementConfig& refinement, std::uint64_t& random_state,
                       Pose& X_ObjectHand,
                       std::array<double, kMaxSolutionDofs>& dofs_rad) noexcept {
  Vector3 axis(symmetric_random(random_state), symmetric_random(random_state),
               symmetric_random(random_state));
  if (axis.squaredNorm() < 1e-12) {
    axis = Vector3::UnitZ();
  }
  const double angle_rad = refinement.max_rotation_rad * symmetric_random(random_state);
  Pose turn = Pose::Identity();
  turn.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  turn.translation() = Vector3(refinement.max_shift_m * symmetric_random(random_state),
                               refinement.max_shift_m * symmetric_random(random_state), 0.0);
  const Pose& X_HandApproach = hand.X_HandApproach();
  X_ObjectHand = candidate.X_ObjectHand() * X_HandApproach * turn * X_HandApproach.inverse();
  const std::vector<models::Dof>& dofs = hand.dofs();
  for (std::size_t i = 0; i < candidate.dof_count; ++i) {
    dofs_rad[i] = std::clamp(
        candidate.dofs_rad[i] + refinement.max_dof_change_rad * symmetric_random(random_state),
        dofs[i].lower, dofs[i].upper);
  }
}

ClosingGraspTester::ClosingGraspTester(
    const models::HandModel& hand, const models::ObjectModel& object,
    const closing::ClearanceField& clearance, const closing::LinkSurfaceSamples& samples,
    const closing::GraspCheckConfig& config, const MonotonicClock& clock,
    const GraspRefinementConfig& refinement, const HoldCheckConfig& hold_check)
    : hand_(hand),
      object_(object),
      clearance_(clearance),
      samples_(samples),
      config_(config),
      clock_(clock),
      refinement_(refinement),
      hold_check_(hold_check) {}

ClosingGraspTester::~ClosingGraspTester() = default;

bool ClosingGraspTester::begin_thread() noexcept {
  try {
    ode_ = std::make_unique<models::OdeThreadScope>();
    check_ = std::make_unique<closing::GraspCheck>(hand_, object_, clearance_, samples_, config_,
                                                   &clock_);
    if (hold_check_.enabled) {
      lift_test_ = std::make_unique<closing::LiftTest>(hand_, object_, hold_check_.lift);
    }
    return true;
  } catch (...) {
    lift_test_.reset();
    check_.reset();
    ode_.reset();
    return false;
  }
}

void ClosingGraspTester::end_thread() noexcept {
  lift_test_.reset();
  check_.reset();
  ode_.reset();
}

bool ClosingGraspTester::test(const CandidatePreGrasp& candidate, TestedGrasp& result) noexcept {
  if (!check_) {
    result.closing_status = ClosingStatus::kInvalidStart;
    return false;
  }
  const std::span<const double> pregrasp(candidate.dofs_rad.data(), candidate.dof_count);
  bool accepted = close_and_record(candidate.X_ObjectHand(), pregrasp, result);
  // Not after a closing that ran out of time: on an overloaded core the
  // perturbed copies would likely too, and stop() waits for them.
  if (accepted || !result.force_closure || refinement_.attempts == 0 ||
      result.closing_status == ClosingStatus::kTimeBudgetReached) {
    return accepted;
  }
  std::uint64_t random = candidate.id;
  std::array<double, kMaxSolutionDofs> dofs_rad{};
  Pose X_ObjectHand = Pose::Identity();
  for (std::size_t attempt = 0; attempt < refinement_.attempts; ++attempt) {
    perturb_candidate(hand_, candidate, refinement_, random, X_ObjectHand, dofs_rad);
    ++result.refinement_closings;
    const std::uint32_t closings = result.refinement_closings;
    TestedGrasp& attempt_result = refinement_scratch_;
    attempt_result = TestedGrasp{};
    if (close_and_record(X_ObjectHand,
                         std::span<const double>(dofs_rad.data(), candidate.dof_count),
                         attempt_result)) {
      result = attempt_result;
      result.refinement_closings = closings;
      result.refined = true;
      return true;
    }
  }
  return false;
}

bool ClosingGraspTester::check_hold(TestedGrasp& grasp) noexcept {
  grasp.hold_checked = true;
  if (!lift_test_) {
    grasp.held = true;
    return true;
  }
  const std::size_t n = grasp.solution.dof_count;
  const closing::LiftTestResult lift =
      lift_test_->run(from_row_major(grasp.solution.X_ObjectHand),
                      std::span<const double>(grasp.solution.closed_dofs_rad.data(), n),
                      std::span<const double>(grasp.breakaway_at.data(), n));
  grasp.held = lift.held;
  return lift.held;
}

bool ClosingGraspTester::close_and_record(const Pose& X_ObjectHand,
                                          std::span<const double> pregrasp_dofs_rad,
                                          TestedGrasp& result) noexcept {
  const closing::GraspCheckResult& checked = check_->check(X_ObjectHand, pregrasp_dofs_rad);
  const closing::ClosingResult& closed = check_->closing();
  const std::size_t dof_count = pregrasp_dofs_rad.size();
  GraspSolution& solution = result.solution;
  solution.dof_count = static_cast<std::uint32_t>(dof_count);
  std::copy_n(pregrasp_dofs_rad.begin(), dof_count, solution.pregrasp_dofs_rad.begin());
  std::copy_n(closed.dofs.begin(), dof_count, solution.closed_dofs_rad.begin());
  std::copy_n(closed.breakaway_at.begin(), dof_count, result.breakaway_at.begin());
  solution.X_ObjectHand = to_row_major(closed.X_ObjectHand);
  const std::size_t amplitude_count = hand_.eigengrasp_count();
  solution.amplitude_count = 0;
  if (amplitude_count <= solution.pregrasp_amplitudes.size() &&
      hand_.dofs_to_amplitudes(pregrasp_dofs_rad,
                               {solution.pregrasp_amplitudes.data(), amplitude_count})) {
    solution.amplitude_count = static_cast<std::uint32_t>(amplitude_count);
  }
  solution.epsilon = checked.quality.epsilon;
  solution.volume = checked.quality.volume;
  result.closing_status = to_online(closed.status);
  result.force_closure = checked.force_closure;
  result.invalid_posture = checked.invalid_posture;
  result.deepest_link_penetration_m = checked.deepest_link_penetration_m;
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
