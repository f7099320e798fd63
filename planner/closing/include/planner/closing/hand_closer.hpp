// One closing check (paper §2.2, reference autoGrasp, graspit-planner.md §5):
// from a pre-grasp, optionally approach along the approach direction until
// something touches (kept only if the palm side did: the links no closing DOF
// moves, e.g. the Barrett palm and knuckles), then close every DOF at its
// closing velocity until each is stopped by contact (object, obstacle, other
// finger) or its limit. Barrett breakaway as modelled: a touching proximal
// link freezes and its distal link keeps closing; rigid DOFs stop whole.
//
// How contact is found: conservative advancement on the clearance field (each link moves at most a
// fraction of its clearance per step, speeds bounded from the joint rates and the links' bounding
// spheres), an exact ODE collision check of the moving links after every
// step, and bisection to contact_tolerance_m of link motion when the check
// hits. The final posture is the touching side of the bisection, so ODE
// reports the contacts there (penetration within the tolerance).
//
// One instance per thread (it owns scratch memory and uses a CollisionWorld).
// close() allocates nothing and is bounded by max_steps and the time budget.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/closing_config.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/core/pose.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace planner::closing {

// Enough for every hand we model (the 20-DOF human hand is the largest).
inline constexpr std::size_t kMaxClosingDofs = 24;

// Why a closing ended: a capped closing is reported, never silent.
enum class ClosingStatus : std::uint8_t {
  converged,            // every moving DOF stopped by contact or its limit
  step_cap_reached,     // ClosingConfig::max_steps stopped it
  time_budget_reached,  // ClosingConfig::time_budget_ns stopped it
  invalid_start,        // the pre-grasp was already in collision (or a link inside the object)
};

enum class DofStop : std::uint8_t {
  not_moving,  // closing velocity 0 (e.g. the Barrett spread)
  contact,     // a link it drives touched something
  limit,       // reached its joint limit
  unfinished,  // still moving when a cap stopped the closing
};

struct ClosingResult {
  ClosingStatus status = ClosingStatus::converged;
  Pose X_ObjectHand = Pose::Identity();  // after the approach
  std::uint32_t dof_count = 0;
  std::array<double, kMaxClosingDofs> dofs{};  // closed posture
  // DOF value at which a breakaway DOF's proximal link stopped; NaN if never.
  std::array<double, kMaxClosingDofs> breakaway_at{};
  std::array<DofStop, kMaxClosingDofs> stop{};
  std::size_t steps = 0;
  std::size_t approach_steps = 0;  // of which the approach's
  double approach_moved_m = 0.0;
  bool palm_touched = false;
};

class HandCloser {
 public:
  // All references must outlive the closer. `clock` may be null (then only
  // the step cap bounds the work, as in deterministic tests).
  HandCloser(const models::HandModel& hand, const ClearanceField& clearance,
             const LinkSurfaceSamples& samples, models::CollisionWorld& world,
             const ClosingConfig& config, const MonotonicClock* clock);

  // pregrasp_dofs: one value per hand DOF. \note allocation-free, bounded.
  const ClosingResult& close(const Pose& X_ObjectHand,
                             std::span<const double> pregrasp_dofs) noexcept;

  const ClosingResult& result() const noexcept { return result_; }
  // Link poses (object frame) at the final posture of the last close().
  std::span<const Pose> link_poses() const noexcept { return X_ObjectLink_; }
  const ClosingConfig& config() const noexcept { return config_; }

 private:
  bool out_of_budget() noexcept;
  bool place(std::span<const double> dofs, std::span<Pose> X_ObjectLink) noexcept;
  bool any_link_inside(std::span<const Pose> X_ObjectLink) const noexcept;
  // Lower bound on a link's clearance; exact below enough_m (and below the
  // step cap), at least that otherwise.
  double clearance_m(std::size_t link, const Pose& X_ObjectLink, double enough_m) const noexcept;
  void approach(std::span<double> dofs) noexcept;
  void close_fingers(std::span<double> dofs) noexcept;
  // One finger step: the time every active DOF advances (the clearances of
  // the links in `mask`, and the DOF limits), and the largest link motion
  // over it (the bisection stops at the contact tolerance of that motion).
  struct FingerStep {
    double step_s = 0.0;
    double max_motion_m = 0.0;
  };
  FingerStep plan_finger_step(std::span<const double> dofs, models::LinkMask mask) noexcept;
  // trial = base + dt_s of every active DOF's closing velocity, placed.
  void advance_fingers(double dt_s) noexcept;
  void update_joint_rates() noexcept;
  models::LinkMask moving_links() const noexcept;
  double link_speed_bound(std::size_t link, std::span<const Pose> X_ObjectLink) const noexcept;
  void stop_dofs_driving(std::size_t link, std::span<const double> dofs) noexcept;
  std::size_t touching_links(std::span<const Pose> X_ObjectLink, models::LinkMask mask) noexcept;

  const models::HandModel& hand_;
  const ClearanceField& clearance_;
  const LinkSurfaceSamples& samples_;
  models::CollisionWorld& world_;
  ClosingConfig config_;
  const MonotonicClock* clock_;

  // Per-hand structure, computed once.
  std::vector<std::vector<int>> link_chain_joints_;  // joints from the link up to the root
  std::vector<std::uint8_t> link_has_samples_;
  std::vector<int> mimic_order_;  // undriven mimic joints, sources first
  std::vector<std::uint8_t> link_is_palm_side_;

  // Scratch, sized once.
  ClosingResult result_;
  Pose X_ObjectHand_ = Pose::Identity();
  std::vector<double> joints_;
  std::vector<double> trial_dofs_;
  std::vector<double> base_dofs_;
  std::vector<double> breakaway_;
  std::vector<std::uint8_t> active_;
  std::vector<double> joint_rates_;  // d joint / d t for the current active set
  // d joint / d dof for each DOF (row-major: dof x joint), current breakaway state.
  std::vector<double> joint_per_dof_;
  std::vector<Pose> X_ObjectLink_;
  std::vector<Pose> X_ObjectLinkTrial_;
  std::vector<models::CollisionContact> contact_scratch_;
  std::vector<std::uint8_t> link_touching_;
  std::int64_t deadline_ns_ = 0;
};

}  // namespace planner::closing
