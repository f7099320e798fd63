// Hand-versus-world collision checks and contact generation in ODE: the
// object as a trimesh, its obstacles, and the hand's link geoms placed from
// FK link poses. One instance per thread (ODE geoms are not thread-safe),
// created after an OdeThreadScope on that thread. After construction the
// queries allocate nothing (proved by tests/models/collision_world_test).
//
// Colliders used (Debian's ODE 0.16 is built without libccd: its native
// pairs, plus our libccd colliders for the pairs it lacks):
// - link box / capsule / sphere vs object trimesh: dCollideBTL, dCollideCCTL,
//   dCollideSTL (OPCODE-based; contacts from the triangles touched);
// - mesh links (imported hands): their convex hulls (dConvex) through our
//   libccd colliders against the object and obstacle trimeshes (MPR per
//   triangle the hull's bounds meet), the table box, every link primitive
//   and each other (hull_colliders.hpp); with
//   MeshLinkCollision::exact_trimesh the meshes themselves through OPCODE's
//   trimesh colliders (trimesh-trimesh against the object: on the BH8-282
//   near the mug hand_collides ~15x and contacts() ~2x slower, models_bench
//   BM_Bh282MugCollision); a final check where a hull fits its link poorly
//   (a hull can only be larger: convex_hull.hpp reports the volume excess
//   per link, 19-44 % on the BH8-282);
// - any link shape wholly inside the object meets no triangle and reports
//   no contact (as in every trimesh collider); the closer and stage 1 catch
//   that case with the distance field, not with ODE;
// - link vs table box: box-box (dBoxBox), capsule-box, sphere-box;
// - cylinder obstacles (stands) become trimeshes so they meet every link
//   shape through the trimesh colliders above;
// - URDF cylinder link shapes become dCylinder (cylinder-box and
//   cylinder-trimesh are native); cylinder-capsule, cylinder-sphere and
//   cylinder-cylinder go through libccd's MPR (convex_penetration.hpp,
//   installed by OdeThreadScope).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"

namespace planner::models {

// Bit i selects link i (hands have at most 64 links).
using LinkMask = std::uint64_t;
inline constexpr LinkMask kAllLinks = ~LinkMask{0};

// The links at or below `link` in the hand's tree (the link itself included).
LinkMask subtree_links(const HandModel& hand, int link) noexcept;

struct CollisionContact {
  enum class Other { object, obstacle, link };
  Vector3 position_m = Vector3::Zero();  // in the object frame
  // Unit; points out of the other body toward the hand link (ODE: "into
  // geom 1" with geom 1 the link).
  Vector3 normal = Vector3::UnitZ();
  double depth_m = 0.0;  // penetration, >= 0
  int link = -1;
  Other other = Other::object;
  int other_index = -1;  // obstacle index or link index; -1 for the object
};

// How mesh link shapes (imported hands) collide.
enum class MeshLinkCollision {
  // Their convex hulls (computed at load, convex_hull.hpp) through the
  // libccd colliders (hull_colliders.hpp): fast, and exact where the link
  // is convex; a hull's volume excess per link says how far off it can be.
  convex_hull,
  // The meshes themselves through OPCODE's trimesh colliders: exact
  // surfaces, several times slower; for a final check of a grasp found on
  // the hulls.
  exact_trimesh,
};

struct CollisionWorldOptions {
  int max_contacts_per_pair = 8;
  MeshLinkCollision mesh_links = MeshLinkCollision::convex_hull;
  bool check_self_collision = true;
  bool include_obstacles = true;
};

class CollisionWorld {
 public:
  CollisionWorld(const HandModel& hand, const ObjectModel& object,
                 CollisionWorldOptions options = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // True if any link in `links` touches the object, an obstacle or (with
  // self-collision on) another hand link. Stops at the first contact
  // (ODE asked for one contact; CONTACTS_UNIMPORTANT only for trimesh and
  // mesh-hull pairs: ODE 0.16's box-box and capsule-box colliders miss deep
  // penetrations with it; the hull colliders give MPR's verdict either way).
  bool hand_collides(std::span<const Pose> X_ObjectLink, LinkMask links = kAllLinks) noexcept;

  // Fills `out` with up to out.size() contacts of the links in `links`;
  // returns how many were written. Sets *truncated when some were dropped.
  std::size_t contacts(std::span<const Pose> X_ObjectLink, LinkMask links,
                       std::span<CollisionContact> out, bool* truncated = nullptr) noexcept;

  std::size_t obstacle_count() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planner::models
