// The on-line search space (the reference's SPACE_APPROACH + POSE_EIGEN):
// b eigengrasp amplitudes plus an approach distance d and two angles w1, w2
// that tilt the hand inside a cone around the user's approach direction,
// pivoting about the hand's approach point:
//
//   X_ReferenceHand = X_HandApproach * Ry(w2) * Rx(w1) * Tz(d) * X_HandApproach^-1
//   X_ObjectHand    = X_ObjectReference * X_ReferenceHand
//
// X_HandApproach is the approach frame in the hand frame (origin = approach
// point, +z = approach direction; approach_space_for() takes it from the
// hand model: the Barrett's palm face, 83.5 mm out along z, where GraspIt!
// pivots on the hand origin). The
// reference X_ObjectReference is the user's current wrist pose in the object
// frame; it is not part of this class, so it can move at any time.
#pragma once

#include <cstddef>
#include <span>

#include "planner/core/pose.hpp"
#include "planner/search/search_state.hpp"

namespace planner::search {

struct ApproachSpaceConfig {
  std::size_t eigengrasp_count = 2;
  // Per-amplitude ranges; the reference's POSE_EIGEN default is [-4, 4],
  // default 0, jump range/4. A hand's own limits should replace them.
  std::array<SearchVariable, kMaxEigengrasps> amplitudes = default_amplitudes();

  // Each cone angle lies in [-half_angle, +half_angle] (the reference's
  // SPACE_APPROACH: +-pi/3, jump pi/6). With round_cone the combined tilt
  // acos(cos w1 cos w2) is also kept within the half-angle (a true cone
  // rather than the reference's square of angles).
  double cone_half_angle_rad = 1.0471975511965976;  // 60 deg
  double cone_max_jump_rad = 0.5235987755982988;    // 30 deg
  bool round_cone = false;

  // d until the first re-target with a known object distance; SPACE_APPROACH
  // is [-30, 200] mm, default 0, jump 100 mm.
  double distance_min_m = -0.030;
  double distance_max_m = 0.200;
  double distance_default_m = 0.0;
  double distance_max_jump_m = 0.100;
  // On re-target with a measured object distance D the range becomes
  // [distance_min_m, D], the default D * fraction and the jump range * fraction
  // (reference: D/2 and 0.33 of the range).
  double retarget_default_fraction = 0.5;
  double retarget_jump_fraction = 0.33;

  Pose X_HandApproach = Pose::Identity();

  static constexpr std::array<SearchVariable, kMaxEigengrasps> default_amplitudes() {
    std::array<SearchVariable, kMaxEigengrasps> amplitudes{};
    for (SearchVariable& amplitude : amplitudes) {
      amplitude = {"eigengrasp", -4.0, 4.0, 0.0, 2.0, false};
    }
    return amplitudes;
  }
};

class ApproachSpace {
 public:
  explicit ApproachSpace(const ApproachSpaceConfig& config);

  std::size_t eigengrasp_count() const { return eigengrasp_count_; }
  std::size_t variable_count() const { return eigengrasp_count_ + kApproachVariableCount; }
  std::size_t distance_index() const { return eigengrasp_count_; }
  std::size_t wrist1_index() const { return eigengrasp_count_ + 1; }
  std::size_t wrist2_index() const { return eigengrasp_count_ + 2; }

  const SearchVariable& variable(std::size_t index) const { return variables_[index]; }
  const ApproachSpaceConfig& config() const { return config_; }
  const Pose& X_HandApproach() const { return X_HandApproach_; }

  // Sets the range of d from the measured distance to the object along the
  // approach (the reference's management pass); returns the new default d.
  double set_object_distance(double object_distance_m);

  SearchState default_state() const;
  std::span<const double> amplitudes(const SearchState& state) const {
    return {state.values.data(), eigengrasp_count_};
  }

  // Within every range (and inside the round cone if configured); tolerance
  // 1e-9 of each range.
  bool contains(const SearchState& state) const;
  bool angles_inside_cone(double wrist1_rad, double wrist2_rad) const;
  // Scales both cone angles down until they fit the round cone; returns
  // whether they had to change (never with the default square cone).
  bool shrink_into_cone(SearchState& state) const;

  Pose X_ReferenceHand(const SearchState& state) const;

  // Inverse of X_ReferenceHand for the approach variables: the (d, w1, w2)
  // whose hand pose best matches X_ReferenceHand (exact when the pose is
  // reachable; otherwise the approach axis is matched and d projected on it),
  // clamped into range. Returns false when clamping was needed.
  bool express(const Pose& X_ReferenceHand, SearchState& state) const;

  // The reference's VariableSet distance: the largest |delta| / range over the
  // variables, the short way round for circular ones. In [0, 1].
  double distance(const SearchState& a, const SearchState& b) const;

 private:
  ApproachSpaceConfig config_;
  std::size_t eigengrasp_count_;
  std::array<SearchVariable, kMaxSearchVariables> variables_{};
  Pose X_HandApproach_;
  Pose X_ApproachHand_;
};

}  // namespace planner::search
