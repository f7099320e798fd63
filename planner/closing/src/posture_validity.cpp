// Branch and bound over link volumes on the exact distance (see
// posture_validity.hpp).
#include "planner/closing/posture_validity.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "planner/models/mesh_distance.hpp"

namespace planner::closing {

namespace {

struct Cell {
  Vector3 center_Shape;
  Vector3 half_m;
};

// Depth of the search: a 0.1 m shape halves to 0.25 mm in 9 levels; each
// level leaves at most 7 siblings on the stack.
constexpr std::size_t kStackCells = 128;

}  // namespace

PostureValidity::PostureValidity(const models::HandModel& hand, const ClearanceField& field,
                                 double resolution_m, std::size_t max_lookups,
                                 const models::TriangleMesh* confirm_mesh, double confirm_above_m,
                                 std::size_t max_confirmations)
    : field_(field),
      resolution_m_(resolution_m),
      max_lookups_(max_lookups),
      confirm_mesh_(confirm_mesh),
      confirm_above_m_(confirm_above_m),
      max_confirmations_(max_confirmations) {
  using Type = models::CollisionShape::Type;
  for (std::size_t link = 0; link < hand.link_count(); ++link) {
    for (const models::CollisionShape& from : hand.links()[link].shapes) {
      Shape shape;
      shape.link = static_cast<int>(link);
      shape.type = from.type;
      shape.X_LinkShape = from.X_LinkShape;
      shape.radius_m = from.radius_m;
      shape.half_length_m = 0.5 * from.length_m;
      switch (from.type) {
        case Type::box:
          shape.half_m = 0.5 * from.box_size_m;
          break;
        case Type::sphere:
          shape.half_m = Vector3::Constant(from.radius_m);
          break;
        case Type::cylinder:
          shape.half_m = Vector3(from.radius_m, from.radius_m, shape.half_length_m);
          break;
        case Type::capsule:
          shape.half_m = Vector3(from.radius_m, from.radius_m, shape.half_length_m + from.radius_m);
          break;
        case Type::mesh:
          if (from.mesh) {
            shape.vertices_Shape = from.mesh->vertices_m;
          }
          break;
      }
      shapes_.push_back(std::move(shape));
    }
  }
}

bool PostureValidity::inside_shape(const Shape& shape, const Vector3& p) const noexcept {
  using Type = models::CollisionShape::Type;
  switch (shape.type) {
    case Type::box:
      return true;
    case Type::sphere:
      return p.norm() <= shape.radius_m;
    case Type::cylinder:
      return std::hypot(p.x(), p.y()) <= shape.radius_m && std::abs(p.z()) <= shape.half_length_m;
    case Type::capsule: {
      const double z = std::clamp(p.z(), -shape.half_length_m, shape.half_length_m);
      return (p - Vector3(0.0, 0.0, z)).norm() <= shape.radius_m;
    }
    case Type::mesh:
      return false;
  }
  return false;
}

LinkPenetration PostureValidity::deepest(std::span<const Pose> X_ObjectLink,
                                         double stop_above_m) const noexcept {
  LinkPenetration result;
  // Depths below this are not resolved further: a closed grasp's contacts sit
  // at the collision tolerance (0.1 mm), far below any limit we check.
  const double floor_m = 2.0 * resolution_m_;
  auto lookup = [&](const Vector3& p_Object) {
    ++result.lookups;
    return field_.exact_distance(p_Object);
  };
  std::array<Cell, kStackCells> stack;
  for (const Shape& shape : shapes_) {
    if (result.capped || result.depth_m > stop_above_m) {
      break;
    }
    const Pose X_ObjectShape =
        X_ObjectLink[static_cast<std::size_t>(shape.link)] * shape.X_LinkShape;
    if (shape.type == models::CollisionShape::Type::mesh) {
      for (const Vector3& v : shape.vertices_Shape) {
        const double depth = -lookup(X_ObjectShape * v);
        if (depth > result.depth_m) {
          result.depth_m = depth;
          result.link = shape.link;
        }
      }
      continue;
    }
    std::size_t top = 0;
    stack[top++] = {Vector3::Zero(), shape.half_m};
    while (top > 0) {
      if (result.depth_m > stop_above_m) {
        break;
      }
      if (result.lookups >= max_lookups_) {
        result.capped = true;
        break;
      }
      const Cell cell = stack[--top];
      const double radius_m = cell.half_m.norm();
      const double depth_at_center = -lookup(X_ObjectShape * cell.center_Shape);
      if (depth_at_center + radius_m <= std::max(result.depth_m + resolution_m_, floor_m)) {
        continue;  // no point of the cell can be deeper by more than the resolution
      }
      if (radius_m <= resolution_m_) {
        if (depth_at_center > result.depth_m && inside_shape(shape, cell.center_Shape)) {
          double depth_m = depth_at_center;
          if (confirm_mesh_ != nullptr && depth_m > confirm_above_m_ &&
              result.confirmations < max_confirmations_) {
            ++result.confirmations;
            const Vector3 p_Object = X_ObjectShape * cell.center_Shape;
            depth_m =
                -std::min(models::exact_signed_distance(*confirm_mesh_, p_Object).signed_distance_m,
                          field_.obstacle_distance(p_Object));
          }
          if (depth_m > result.depth_m) {
            result.depth_m = depth_m;
            result.link = shape.link;
          }
        }
        continue;
      }
      // Split the axes at least half as long as the longest, so cells stay
      // near cubic (a 85 x 27 x 21 mm box first splits along its length).
      const double longest = cell.half_m.maxCoeff();
      std::array<int, 3> splits{};
      for (int axis = 0; axis < 3; ++axis) {
        splits[static_cast<std::size_t>(axis)] = cell.half_m[axis] >= 0.5 * longest ? 2 : 1;
      }
      const Vector3 child_half(cell.half_m.x() / splits[0], cell.half_m.y() / splits[1],
                               cell.half_m.z() / splits[2]);
      for (int i = 0; i < splits[0]; ++i) {
        for (int j = 0; j < splits[1]; ++j) {
          for (int k = 0; k < splits[2]; ++k) {
            if (top == kStackCells) {
              result.capped = true;
              continue;
            }
            const Vector3 offset((2 * i + 1 - splits[0]) * child_half.x(),
                                 (2 * j + 1 - splits[1]) * child_half.y(),
                                 (2 * k + 1 - splits[2]) * child_half.z());
            stack[top++] = {cell.center_Shape + offset, child_half};
          }
        }
      }
    }
  }
  return result;
}

}  // namespace planner::closing
