// "x,y,z" directions (see direction_text.hpp).
#include "planner/core/direction_text.hpp"

#include <cstdio>

namespace planner {

std::optional<Vector3> parse_direction_text(const char* text) noexcept {
  if (text == nullptr) {
    return std::nullopt;
  }
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  char tail = 0;
  if (std::sscanf(text, "%lf,%lf,%lf%c", &x, &y, &z, &tail) != 3) {
    return std::nullopt;
  }
  const Vector3 direction(x, y, z);
  if (!direction.allFinite() || direction.norm() < 1e-9) {
    return std::nullopt;
  }
  return direction.normalized();
}

}  // namespace planner
