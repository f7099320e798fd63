#include "planner/core/pose.hpp"

namespace planner {

std::array<double, 16> to_row_major(const Pose& X_AB) {
  std::array<double, 16> values{};
  const Eigen::Matrix4d& matrix = X_AB.matrix();
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      values[static_cast<std::size_t>(row) * 4 + static_cast<std::size_t>(column)] =
          matrix(row, column);
    }
  }
  return values;
}

Pose from_row_major(const std::array<double, 16>& values) {
  Pose X_AB = Pose::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 4; ++column) {
      X_AB.matrix()(row, column) =
          values[static_cast<std::size_t>(row) * 4 + static_cast<std::size_t>(column)];
    }
  }
  return X_AB;
}

}  // namespace planner
