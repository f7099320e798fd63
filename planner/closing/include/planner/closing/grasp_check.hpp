// The whole stage-2 check of one pre-grasp (paper §2.2): close the hand
// (HandCloser), take the ODE contacts at the closed posture, and compute the
// exact 6-D Ferrari-Canny epsilon (and the GWS volume) with the quality
// module's fast method. A grasp is accepted when the closing converged, it
// has force closure, epsilon exceeds a threshold and no link lies inside
// the object by more than a bound (PostureValidity, independent of ODE).
//
// One instance per thread: construct it on the thread that runs check(),
// inside an models::OdeThreadScope (it owns an ODE CollisionWorld).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/closing_config.hpp"
#include "planner/closing/grasp_contacts.hpp"
#include "planner/closing/hand_closer.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/closing/posture_validity.hpp"
#include "planner/core/monotonic_clock.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/quality/grasp_quality.hpp"

namespace planner::closing {

struct GraspCheckConfig {
  ClosingConfig closing;
  ContactModelConfig contacts;
  // Acceptance: force closure and epsilon above this (torque scaled by the
  // object's max radius, unit normal forces, L1 GWS). Measured against the
  // lift test (issue 6; tests/closing/lift_diagnostic, 66 force-closure
  // grasps of the bench's candidates on the 12 built-in objects): above
  // 0 / 0.02 / 0.05 / 0.08 / 0.10 / 0.15 it accepts 66 / 50 / 31 / 21 / 17 /
  // 7 of them and 68 / 68 / 77 / 76 / 82 / 100 % of those hold. 0.05 stays:
  // in `grasp-tool bench` 0.10 raised the lift success only from 0.73 to
  // 0.80 (74 and 64 tests, within noise) but doubled the median time to a
  // first solution (0.20 -> 0.41 s) and solved 51 instead of 57 of 96 runs.
  double epsilon_threshold = 0.05;
  // The GWS volume of accepted grasps, a second and full hull: about 40 % of
  // the closing check's instructions on the closing_verdicts set (callgrind,
  // after the faster closing steps), for a figure nothing ranks or accepts
  // by. Off in the planner; grasp-tool plan turns it on for its report.
  bool compute_volume = false;
  std::size_t max_quality_contacts = 16;
  std::size_t max_raw_contacts = 96;
  // Facet pool of the quality solver (~250 bytes each); a grasp needing more
  // is rejected as capacity_exceeded and counted.
  std::size_t max_facets = 50'000;
  // Validity, checked on every grasp that would be accepted: the deepest
  // point of any link volume may lie at most this far inside the object or
  // an obstacle (PostureValidity: exact distance field, independent of the
  // ODE colliders that produced the posture). A grasp over it is rejected
  // and flagged invalid_posture. The check certifies the depth to within
  // validity_resolution_m, and rejects unless depth + resolution <= limit.
  double max_link_penetration_m = 0.001;
  double validity_resolution_m = 2.5e-4;
  // How mesh links (imported hands) collide while closing: their convex
  // hulls (fast) or the exact meshes (models::MeshLinkCollision).
  models::MeshLinkCollision mesh_links = models::MeshLinkCollision::convex_hull;
};

struct GraspCheckResult {
  quality::QualityResult quality;
  bool force_closure = false;
  bool accepted = false;
  std::size_t contact_count = 0;
  double max_penetration_m = 0.0;
  bool raw_contacts_truncated = false;
  // From the validity check (run only on grasps passing the quality test).
  bool validity_checked = false;
  bool invalid_posture = false;
  double deepest_link_penetration_m = 0.0;
  int deepest_link = -1;
};

class GraspCheck {
 public:
  // hand, object, clearance and samples must outlive the check (the validity
  // check re-measures near-violations on object.mesh).
  GraspCheck(const models::HandModel& hand, const models::ObjectModel& object,
             const ClearanceField& clearance, const LinkSurfaceSamples& samples,
             const GraspCheckConfig& config, const MonotonicClock* clock);

  // \note allocation-free after construction; bounded (ClosingConfig caps).
  const GraspCheckResult& check(const Pose& X_ObjectHand,
                                std::span<const double> pregrasp_dofs) noexcept;

  const GraspCheckResult& result() const noexcept { return result_; }
  const ClosingResult& closing() const noexcept { return closer_.result(); }
  std::span<const ContactRecord> contacts() const noexcept {
    return {records_.data(), result_.contact_count};
  }
  std::span<const Pose> link_poses() const noexcept { return closer_.link_poses(); }
  const GraspCheckConfig& config() const noexcept { return config_; }
  models::CollisionWorld& world() noexcept { return world_; }

 private:
  GraspCheckConfig config_;
  models::CollisionWorld world_;
  HandCloser closer_;
  PostureValidity validity_;
  GraspContactModel contact_model_;
  quality::GraspEvaluator evaluator_;
  quality::WrenchFrame frame_;
  std::vector<models::CollisionContact> raw_;
  std::vector<quality::Contact> quality_contacts_;
  std::vector<ContactRecord> records_;
  GraspCheckResult result_;
};

}  // namespace planner::closing
