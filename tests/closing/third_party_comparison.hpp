// Our Barrett and the third-party BH8-282 (third_party_barrett.hpp) closing
// from the same pre-grasps: stage-1 candidates of ours (the stage-2 bench's
// collect_pregrasps), each checked by both hands (GraspCheck: approach,
// close, contacts, exact epsilon), theirs with its mesh links as hulls or
// as exact trimeshes. For the closing test and the closing bench.
#pragma once

#include <string>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/bench_support.hpp"
#include "planner/online/stage2_bench.hpp"
#include "third_party_barrett.hpp"

namespace third_party {

struct ClosingTally {
  std::size_t closings = 0;
  std::size_t converged = 0;
  std::size_t force_closure = 0;  // of the converged
  std::size_t accepted = 0;
  std::size_t invalid_start = 0;  // the pre-grasp already touched (theirs is not ours)
  double cpu_s = 0.0;             // GraspCheck::check time, this thread
  double force_closure_rate() const {
    return converged > 0 ? static_cast<double>(force_closure) / static_cast<double>(converged)
                         : 0.0;
  }
  double cpu_ms_per_closing() const {
    return closings > 0 ? 1e3 * cpu_s / static_cast<double>(closings) : 0.0;
  }
};

// Everything one object's comparison needs, built once.
class ClosingComparison {
 public:
  ClosingComparison(const std::string& object_name, std::size_t candidates)
      : ours_(planner::models::load_hand("barrett")),
        theirs_(make_bh282_like(ours_)),
        object_(planner::models::make_builtin_object(object_name)),
        field_(object_.mesh),
        clearance_(object_, field_),
        our_samples_(ours_, config_.closing.sample_spacing_m),
        their_samples_(theirs_.hand, config_.closing.sample_spacing_m) {
    // One stage-1 run per bench direction keeps a dozen candidates or so:
    // more seeds until there are enough (deterministic).
    planner::online::Stage2BenchOptions options;
    for (std::uint64_t seed = 1; pregrasps_.size() < candidates && seed < 1000; seed += 100) {
      options.seed = seed;
      options.candidates_per_object = candidates - pregrasps_.size();
      for (auto& pregrasp : planner::online::collect_pregrasps(ours_, object_, field_, options)) {
        pregrasps_.push_back(std::move(pregrasp));
      }
    }
  }

  std::size_t pregrasp_count() const { return pregrasps_.size(); }

  // Closes every pre-grasp with ours (theirs = false) or theirs.
  ClosingTally run(bool theirs, planner::models::MeshLinkCollision mesh_links) const {
    planner::closing::GraspCheckConfig config = config_;
    config.mesh_links = mesh_links;
    const planner::models::HandModel& hand = theirs ? theirs_.hand : ours_;
    planner::closing::GraspCheck check(hand, object_, clearance_,
                                       theirs ? their_samples_ : our_samples_, config, nullptr);
    ClosingTally tally;
    for (const planner::online::PreGrasp& pregrasp : pregrasps_) {
      const planner::Pose X_ObjectHand =
          theirs ? theirs_.X_ObjectTheirs(pregrasp.X_ObjectHand) : pregrasp.X_ObjectHand;
      const double start_s = planner::online::thread_cpu_s();
      const planner::closing::GraspCheckResult& result =
          check.check(X_ObjectHand, pregrasp.dofs_rad);
      tally.cpu_s += planner::online::thread_cpu_s() - start_s;
      ++tally.closings;
      tally.invalid_start +=
          check.closing().status == planner::closing::ClosingStatus::invalid_start ? 1 : 0;
      if (check.closing().status == planner::closing::ClosingStatus::converged) {
        ++tally.converged;
        tally.force_closure += result.force_closure ? 1 : 0;
        tally.accepted += result.accepted ? 1 : 0;
      }
    }
    return tally;
  }

 private:
  planner::models::OdeThreadScope ode_;
  planner::closing::GraspCheckConfig config_;
  planner::models::HandModel ours_;
  AlignedHand theirs_;
  planner::models::ObjectModel object_;
  planner::models::SignedDistanceField field_;
  planner::closing::ClearanceField clearance_;
  planner::closing::LinkSurfaceSamples our_samples_;
  planner::closing::LinkSurfaceSamples their_samples_;
  std::vector<planner::online::PreGrasp> pregrasps_;
};

}  // namespace third_party
