#include "planner/search/hand_legality.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace planner::search {

namespace {

using models::CollisionShape;

struct SphereBounds {
  Vector3 center_Shape = Vector3::Zero();
  double outer_radius_m = 0.0;
  double inscribed_radius_m = 0.0;
};

SphereBounds bounds_of(const CollisionShape& shape) {
  SphereBounds bounds;
  switch (shape.type) {
    case CollisionShape::Type::box:
      bounds.outer_radius_m = 0.5 * shape.box_size_m.norm();
      bounds.inscribed_radius_m = 0.5 * shape.box_size_m.minCoeff();
      break;
    case CollisionShape::Type::sphere:
      bounds.outer_radius_m = shape.radius_m;
      bounds.inscribed_radius_m = shape.radius_m;
      break;
    case CollisionShape::Type::cylinder:
      bounds.outer_radius_m = std::hypot(shape.radius_m, 0.5 * shape.length_m);
      bounds.inscribed_radius_m = std::min(shape.radius_m, 0.5 * shape.length_m);
      break;
    case CollisionShape::Type::capsule:
      bounds.outer_radius_m = shape.radius_m + 0.5 * shape.length_m;
      bounds.inscribed_radius_m = shape.radius_m;
      break;
    case CollisionShape::Type::mesh: {
      // Centre of the vertex bounds; a mesh's centre may lie outside it, so
      // no inscribed radius.
      if (shape.mesh && !shape.mesh->vertices_m.empty()) {
        Vector3 low = shape.mesh->vertices_m.front();
        Vector3 high = low;
        for (const Vector3& vertex : shape.mesh->vertices_m) {
          low = low.cwiseMin(vertex);
          high = high.cwiseMax(vertex);
        }
        bounds.center_Shape = 0.5 * (low + high);
        for (const Vector3& vertex : shape.mesh->vertices_m) {
          bounds.outer_radius_m =
              std::max(bounds.outer_radius_m, (vertex - bounds.center_Shape).norm());
        }
      }
      break;
    }
  }
  return bounds;
}

}  // namespace

HandLegality::HandLegality(PosedHand& posed_hand, models::CollisionWorld& world,
                           const models::SignedDistanceField& distance_field,
                           const models::ObjectModel& object, bool check_self_collision)
    : posed_hand_(posed_hand),
      world_(world),
      distance_field_(distance_field),
      distance_error_m_(std::sqrt(3.0) * distance_field.cell_size_m()),
      check_self_collision_(check_self_collision),
      obstacles_(object.obstacles),
      self_pairs_(posed_hand.hand().self_collision_pairs()) {
  const auto& links = posed_hand.hand().links();
  for (std::size_t link = 0; link < links.size(); ++link) {
    for (const CollisionShape& shape : links[link].shapes) {
      const SphereBounds bounds = bounds_of(shape);
      ShapeSphere sphere{static_cast<int>(link), shape.X_LinkShape * bounds.center_Shape,
                         bounds.outer_radius_m,  bounds.inscribed_radius_m,
                         parts_.size(),          0};
      if (shape.type == CollisionShape::Type::box) {
        // Boxes are split into pieces of at most kPartEdge_m per side, each
        // with its own (much tighter) bounding sphere.
        constexpr double kPartEdge_m = 0.03;
        const Eigen::Vector3i pieces =
            (shape.box_size_m / kPartEdge_m).array().ceil().cast<int>().cwiseMax(1);
        const Vector3 piece_size = shape.box_size_m.cwiseQuotient(pieces.cast<double>());
        for (int x = 0; x < pieces.x(); ++x) {
          for (int y = 0; y < pieces.y(); ++y) {
            for (int z = 0; z < pieces.z(); ++z) {
              const Vector3 corner = -0.5 * shape.box_size_m;
              const Vector3 centre_Shape =
                  corner + piece_size.cwiseProduct(Vector3(x + 0.5, y + 0.5, z + 0.5));
              parts_.push_back({shape.X_LinkShape * centre_Shape, 0.5 * piece_size.norm()});
            }
          }
        }
        sphere.part_count = parts_.size() - sphere.first_part;
      }
      shapes_.push_back(sphere);
    }
  }
  shape_centers_Object_.resize(shapes_.size());
}

bool HandLegality::is_legal(const HandPlacement& placement) noexcept {
  ++statistics_.checks;
  posed_hand_.place(placement);
  const std::span<const Pose> X_ObjectLink = posed_hand_.X_ObjectLink();

  models::LinkMask undecided = 0;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const ShapeSphere& shape = shapes_[i];
    const Vector3 center_Object =
        X_ObjectLink[static_cast<std::size_t>(shape.link)] * shape.center_Link;
    shape_centers_Object_[i] = center_Object;
    const double object_distance_m = distance_field_.distance(center_Object);
    // A wrong sign would make this rule reject a clear state, so it also
    // needs the interpolated node values to agree.
    if (object_distance_m + distance_error_m_ < shape.inscribed_radius_m &&
        distance_field_.coarse_distance(center_Object) + distance_error_m_ <
            shape.inscribed_radius_m) {
      ++statistics_.decided_penetrating;
      return false;
    }
    // A tiny slack on the obstacle side covers rounding in the placement.
    // Signed distances: a point inside an obstacle is near it for any radius.
    bool near_object = object_distance_m - distance_error_m_ <= shape.outer_radius_m;
    bool near_obstacle = obstacles_.signed_distance(center_Object) <= shape.outer_radius_m + 1e-6;
    if ((near_object || near_obstacle) && shape.part_count > 0) {
      // Near by the whole shape's sphere: ask its pieces' spheres.
      const bool object_near_before = near_object;
      const bool obstacle_near_before = near_obstacle;
      near_object = false;
      near_obstacle = false;
      const Pose& X_ObjectShapeLink = X_ObjectLink[static_cast<std::size_t>(shape.link)];
      for (std::size_t p = shape.first_part; p < shape.first_part + shape.part_count; ++p) {
        const Vector3 part_Object = X_ObjectShapeLink * parts_[p].center_Link;
        near_object = near_object || (object_near_before &&
                                      distance_field_.distance(part_Object) - distance_error_m_ <=
                                          parts_[p].outer_radius_m);
        near_obstacle =
            near_obstacle || (obstacle_near_before && obstacles_.signed_distance(part_Object) <=
                                                          parts_[p].outer_radius_m + 1e-6);
        if (near_object && (near_obstacle || !obstacle_near_before)) {
          break;
        }
      }
    }
    if (near_object || near_obstacle) {
      undecided |= models::LinkMask{1} << shape.link;
    }
  }

  if (check_self_collision_) {
    for (const auto& [a, b] : self_pairs_) {
      const models::LinkMask pair_bits = (models::LinkMask{1} << a) | (models::LinkMask{1} << b);
      if ((undecided & pair_bits) != 0) {
        continue;  // ODE checks the pair with that link anyway
      }
      for (std::size_t i = 0; i < shapes_.size(); ++i) {
        if (shapes_[i].link != a) {
          continue;
        }
        for (std::size_t j = 0; j < shapes_.size(); ++j) {
          if (shapes_[j].link == b &&
              (shape_centers_Object_[i] - shape_centers_Object_[j]).norm() <=
                  shapes_[i].outer_radius_m + shapes_[j].outer_radius_m) {
            undecided |= models::LinkMask{1} << a;
          }
        }
      }
    }
  }

  if (undecided == 0) {
    ++statistics_.decided_clear;
    return true;
  }
  ++statistics_.ode_queries;
  statistics_.ode_links += static_cast<std::uint64_t>(std::popcount(undecided));
  const bool collides = world_.hand_collides(X_ObjectLink, undecided);
  statistics_.ode_collisions += collides ? 1 : 0;
  return !collides;
}

}  // namespace planner::search
