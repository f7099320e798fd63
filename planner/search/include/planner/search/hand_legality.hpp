// The real stage-1 legality check: the placed hand must not touch the object,
// its obstacles (table, stand) or itself. Cheap tests decide most states and
// ODE is asked only what they cannot decide:
// - every collision shape of every link has a bounding sphere (outer radius)
//   and, for convex primitives, an inscribed radius about the same centre;
//   boxes (all Barrett links) are also split into pieces of <= 30 mm with
//   their own spheres, asked only when the whole-shape sphere is near;
// - the object's signed-distance field, trusted to within its interpolation
//   error sqrt(3) * cell size (the distance is 1-Lipschitz), then says
//     d - error > outer radius        -> the shape cannot touch the object,
//     d + error < inscribed radius    -> the shape certainly penetrates it
//                                        (this also catches shapes wholly
//                                        inside the object, which ODE's
//                                        trimesh colliders do not report);
// - obstacles are boxes and cylinders: exact point distances;
// - self-collision pairs whose shape spheres do not overlap are skipped;
// - the links left undecided go to CollisionWorld::hand_collides as a mask.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/models/collision_world.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/obstacle_distance_field.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/search/posed_hand.hpp"
#include "planner/search/state_evaluation.hpp"

namespace planner::search {

struct HandLegalityStatistics {
  std::uint64_t checks = 0;
  std::uint64_t decided_clear = 0;        // every shape culled: legal without ODE
  std::uint64_t decided_penetrating = 0;  // a shape certainly inside the object
  std::uint64_t ode_queries = 0;          // hand_collides calls
  std::uint64_t ode_links = 0;            // links passed to them
  std::uint64_t ode_collisions = 0;
};

class HandLegality final : public LegalityCheck {
 public:
  // All references must outlive this object. The world must have been built
  // for the same hand and object (and on the calling thread's ODE scope).
  HandLegality(PosedHand& posed_hand, models::CollisionWorld& world,
               const models::SignedDistanceField& distance_field, const models::ObjectModel& object,
               bool check_self_collision = true);

  bool is_legal(const HandPlacement& placement) noexcept override;

  const HandLegalityStatistics& statistics() const { return statistics_; }
  void clear_statistics() { statistics_ = {}; }

 private:
  struct ShapeSphere {
    int link;
    Vector3 center_Link;
    double outer_radius_m;
    double inscribed_radius_m;  // 0 when the shape's centre may lie outside it
    std::size_t first_part;     // box pieces in parts_ (none for other shapes)
    std::size_t part_count;
  };
  struct PartSphere {
    Vector3 center_Link;
    double outer_radius_m;
  };
  PosedHand& posed_hand_;
  models::CollisionWorld& world_;
  const models::SignedDistanceField& distance_field_;
  double distance_error_m_;
  bool check_self_collision_;
  std::vector<ShapeSphere> shapes_;
  std::vector<PartSphere> parts_;
  models::ObstacleDistanceField obstacles_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<Vector3> shape_centers_Object_;  // scratch, one per shape
  HandLegalityStatistics statistics_;
};

}  // namespace planner::search
