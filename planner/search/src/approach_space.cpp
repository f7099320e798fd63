#include "planner/search/approach_space.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace planner::search {

namespace {

double clamp_into(const SearchVariable& variable, double value, bool& clamped) {
  const double result = std::clamp(value, variable.min_value, variable.max_value);
  clamped = clamped || result != value;
  return result;
}

}  // namespace

ApproachSpace::ApproachSpace(const ApproachSpaceConfig& config)
    : config_(config),
      eigengrasp_count_(std::min(config.eigengrasp_count, kMaxEigengrasps)),
      X_HandApproach_(config.X_HandApproach),
      X_ApproachHand_(config.X_HandApproach.inverse()) {
  assert(config.eigengrasp_count >= 1 && config.eigengrasp_count <= kMaxEigengrasps);
  for (std::size_t i = 0; i < eigengrasp_count_; ++i) {
    variables_[i] = config.amplitudes[i];
  }
  variables_[distance_index()] = {"dist",
                                  config.distance_min_m,
                                  config.distance_max_m,
                                  config.distance_default_m,
                                  config.distance_max_jump_m,
                                  false};
  const double half = config.cone_half_angle_rad;
  variables_[wrist1_index()] = {"wrist 1", -half, half, 0.0, config.cone_max_jump_rad, false};
  variables_[wrist2_index()] = {"wrist 2", -half, half, 0.0, config.cone_max_jump_rad, false};
}

double ApproachSpace::set_object_distance(double object_distance_m) {
  SearchVariable& distance = variables_[distance_index()];
  // Keep the range non-empty even when the hand already touches the object.
  distance.max_value = std::max(object_distance_m, distance.min_value + 1e-3);
  // As the reference: the default is a fraction of the object distance, the
  // jump a fraction of the whole range (objDist/2 and 0.33 * (objDist + 30 mm)).
  distance.default_value = std::clamp(config_.retarget_default_fraction * object_distance_m,
                                      distance.min_value, distance.max_value);
  distance.max_jump = config_.retarget_jump_fraction * distance.range();
  return distance.default_value;
}

SearchState ApproachSpace::default_state() const {
  SearchState state;
  for (std::size_t i = 0; i < variable_count(); ++i) {
    state.values[i] = variables_[i].default_value;
  }
  return state;
}

bool ApproachSpace::angles_inside_cone(double wrist1_rad, double wrist2_rad) const {
  if (!config_.round_cone) {
    return true;
  }
  return std::cos(wrist1_rad) * std::cos(wrist2_rad) >=
         std::cos(config_.cone_half_angle_rad) - 1e-12;
}

bool ApproachSpace::contains(const SearchState& state) const {
  for (std::size_t i = 0; i < variable_count(); ++i) {
    const SearchVariable& variable = variables_[i];
    const double tolerance = 1e-9 * variable.range();
    if (state.values[i] < variable.min_value - tolerance ||
        state.values[i] > variable.max_value + tolerance) {
      return false;
    }
  }
  return angles_inside_cone(state.values[wrist1_index()], state.values[wrist2_index()]);
}

Pose ApproachSpace::X_ReferenceHand(const SearchState& state) const {
  const double distance_m = state.values[distance_index()];
  const double wrist1_rad = state.values[wrist1_index()];
  const double wrist2_rad = state.values[wrist2_index()];
  // Ry(w2) * Rx(w1) * Tz(d), written out: the rotation's third column is the
  // tilted approach axis and the translation is d along it.
  const Matrix3 rotation = (Eigen::AngleAxisd(wrist2_rad, Vector3::UnitY()) *
                            Eigen::AngleAxisd(wrist1_rad, Vector3::UnitX()))
                               .toRotationMatrix();
  Pose X_ApproachTilted = Pose::Identity();
  X_ApproachTilted.linear() = rotation;
  X_ApproachTilted.translation() = rotation.col(2) * distance_m;
  return X_HandApproach_ * X_ApproachTilted * X_ApproachHand_;
}

bool ApproachSpace::express(const Pose& X_ReferenceHand, SearchState& state) const {
  const Pose X_ApproachTilted = X_ApproachHand_ * X_ReferenceHand * X_HandApproach_;
  const Vector3 axis = X_ApproachTilted.linear().col(2);
  // Third column of Ry(w2) Rx(w1) is (sin w2 cos w1, -sin w1, cos w2 cos w1).
  double wrist1_rad = -std::asin(std::clamp(axis.y(), -1.0, 1.0));
  double wrist2_rad = std::atan2(axis.x(), axis.z());
  double distance_m = axis.dot(X_ApproachTilted.translation());
  bool clamped = false;
  distance_m = clamp_into(variables_[distance_index()], distance_m, clamped);
  wrist1_rad = clamp_into(variables_[wrist1_index()], wrist1_rad, clamped);
  wrist2_rad = clamp_into(variables_[wrist2_index()], wrist2_rad, clamped);
  state.values[distance_index()] = distance_m;
  state.values[wrist1_index()] = wrist1_rad;
  state.values[wrist2_index()] = wrist2_rad;
  return shrink_into_cone(state) ? false : !clamped;
}

bool ApproachSpace::shrink_into_cone(SearchState& state) const {
  double& wrist1_rad = state.values[wrist1_index()];
  double& wrist2_rad = state.values[wrist2_index()];
  if (angles_inside_cone(wrist1_rad, wrist2_rad)) {
    return false;
  }
  // Shrink both angles towards the axis until the tilt fits the round cone
  // (bisection on the common scale; 40 halvings reach double resolution).
  double inside_scale = 0.0;
  double outside_scale = 1.0;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double scale = 0.5 * (inside_scale + outside_scale);
    if (angles_inside_cone(scale * wrist1_rad, scale * wrist2_rad)) {
      inside_scale = scale;
    } else {
      outside_scale = scale;
    }
  }
  wrist1_rad *= inside_scale;
  wrist2_rad *= inside_scale;
  return true;
}

double ApproachSpace::distance(const SearchState& a, const SearchState& b) const {
  double largest = 0.0;
  for (std::size_t i = 0; i < variable_count(); ++i) {
    const SearchVariable& variable = variables_[i];
    const double range = variable.range();
    if (range <= 0.0) {
      continue;
    }
    double delta = std::abs(a.values[i] - b.values[i]);
    if (variable.circular) {
      delta = std::min(delta, range - delta);
    }
    largest = std::max(largest, delta / range);
  }
  return largest;
}

}  // namespace planner::search
