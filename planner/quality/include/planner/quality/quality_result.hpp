// The answer of every epsilon/volume computation, fast or reference, and the
// closure decisions taken from it with an explicit numerical margin.
#pragma once

#include <string_view>

namespace planner::quality {

enum class QualityStatus {
  ok,                    // epsilon (and volume, if asked) are valid
  not_full_dimensional,  // fewer than D+1 affinely independent wrenches: flat GWS
  invalid_input,         // NaN/inf wrench, zero or NaN normal, bad friction
  capacity_exceeded,     // more points/vertices than the solver was sized for
  numerical_failure,     // the hull code could not build a consistent hull
};

std::string_view to_string(QualityStatus status) noexcept;

struct QualityResult {
  // Radius of the largest origin-centred ball inside the GWS (torque-scaled
  // units); 0 whenever the origin is not strictly inside or status != ok.
  double epsilon = 0.0;
  // Hull volume; 0 when flat or failed; NaN when the call did not compute it.
  double volume = 0.0;
  QualityStatus status = QualityStatus::ok;
  // Points added to the polytope (fast path) - a cost diagnostic.
  int iterations = 0;
};

// Margin for the closure decisions: epsilon must exceed it, so a grasp whose
// origin sits on the hull boundary up to rounding is never called closed.
inline constexpr double kClosureMargin = 1e-9;

inline bool is_closed(const QualityResult& result, double margin = kClosureMargin) noexcept {
  return result.status == QualityStatus::ok && result.epsilon > margin;
}

}  // namespace planner::quality
