// Mesh-link convex hulls in ODE: a dConvex geom per hull whose colliders
// are ours (ODE itself sees only the hull's bounding box, for the geom's
// AABB), on libccd's MPR (registered with the cylinder ones by
// register_convex_colliders(), convex_penetration.hpp), so an imported mesh
// hand collides at primitive speed instead of through OPCODE's
// trimesh-trimesh collider:
// - hull vs sphere, box, capsule, cylinder, hull: one contact, MPR's
//   verdict and position, depth and normal refined as for the cylinder
//   pairs (the minimum of h(n) over a local search from MPR's direction,
//   the centres' line and the box faces);
// - hull vs trimesh: the triangles whose bounds meet the hull's (a
//   bounding-volume tree per trimesh, TriangleBvh), MPR per hull-triangle
//   pair, one contact per touching triangle, at most the contact count
//   asked, the deepest kept when more touch (as ODE's OPCODE colliders);
//   with CONTACTS_UNIMPORTANT, the first one. The normal is the triangle's
//   outward normal and the depth how far the hull reaches below its plane,
//   unless MPR's direction separates the pair by more than
//   kFaceNormalPreference_m less (the hull meets the triangle only at an
//   edge, from the side): then that direction and the depth along it (not
//   refined to the minimum: at most ~40 % deeper, never shallower).
// Normals point into geom 1 (the hull), depths are >= 0. Every collide is
// allocation-free and bounded (MPR and the refinement have iteration caps).
#pragma once

#include <ode/ode.h>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

// See the header comment: a face contact is kept unless another direction
// is this much shallower (above the closing's 0.1 mm contact tolerance, so
// a flat contact stays flat).
inline constexpr double kFaceNormalPreference_m = 5e-4;

// An axis-aligned bounding-box tree over a mesh's triangles (mesh frame).
// Built once; queries are allocation-free.
class TriangleBvh {
 public:
  explicit TriangleBvh(const TriangleMesh& mesh);

  const TriangleMesh& mesh() const noexcept { return mesh_; }

  // Calls visit(triangle index) for every triangle whose bounds meet the
  // box [low, high] (mesh frame) until visit returns false; returns false
  // then.
  template <typename Visit>
  bool visit_overlapping(const Vector3& low, const Vector3& high, Visit&& visit) const noexcept {
    if (nodes_.empty()) {
      return true;
    }
    std::array<std::uint32_t, 64> stack{};
    std::size_t depth = 0;
    stack[depth++] = 0;
    while (depth > 0) {
      const Node& node = nodes_[stack[--depth]];
      if ((node.low.array() > high.array()).any() || (node.high.array() < low.array()).any()) {
        continue;
      }
      if (node.count > 0) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
          if (!visit(order_[i])) {
            return false;
          }
        }
        continue;
      }
      // Balanced by construction (median splits), so 64 levels never fill.
      stack[depth++] = node.first;
      stack[depth++] = node.first + 1;
    }
    return true;
  }

 private:
  struct Node {
    Vector3 low = Vector3::Zero();
    Vector3 high = Vector3::Zero();
    std::uint32_t first = 0;  // leaf: first of order_; inner: left child (right = first + 1)
    std::uint32_t count = 0;  // > 0 for leaves
  };
  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
             const std::vector<Vector3>& centroids);

  TriangleMesh mesh_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

// The trimesh geoms a hull may meet, with their trees; a trimesh not listed
// is searched triangle by triangle (correct, slower).
struct TrimeshTree {
  dGeomID geom = nullptr;
  const TriangleBvh* bvh = nullptr;
};

// What a hull's dConvex geom carries (dGeomSetData), for its colliders.
struct HullGeomData {
  static constexpr std::uint32_t kTag = 0x48554c4c;  // "HULL"
  std::uint32_t tag = kTag;
  std::span<const Vector3> vertices_Shape;
  Vector3 center_Shape = Vector3::Zero();  // vertex mean: inside the hull
  // The hull's edge graph (ConvexShape::neighbours).
  std::span<const std::uint32_t> neighbour_begin;
  std::span<const std::uint32_t> neighbours;
  // Its extent along the 13 kSlabAxes (shape frame, about center_Shape): a
  // 26-sided bound that rejects most triangles near the hull before MPR
  // (a non-touching hand_collides had to run MPR on every triangle inside
  // the hull's box to prove it apart).
  std::array<double, 13> slab_low{};
  std::array<double, 13> slab_high{};
  std::span<const TrimeshTree> trimeshes;
  // Where the support function's climbing last ended, overall and along
  // -x, +x, -y, +y, -z, +z (the hull's world box): a link moves little
  // between two collides, so the next climb is a step or two. Written by
  // the colliders; a geom belongs to one thread's collision world.
  mutable std::uint32_t support_hint = 0;
  mutable std::array<std::uint32_t, 6> bound_hints{};
};

// The axes of HullGeomData's slabs: x, y, z, the six face diagonals and the
// four body diagonals of a cube (not normalised; only compared).
inline constexpr std::array<std::array<double, 3>, 13> kSlabAxes = {{{1, 0, 0},
                                                                     {0, 1, 0},
                                                                     {0, 0, 1},
                                                                     {1, 1, 0},
                                                                     {1, -1, 0},
                                                                     {1, 0, 1},
                                                                     {1, 0, -1},
                                                                     {0, 1, 1},
                                                                     {0, 1, -1},
                                                                     {1, 1, 1},
                                                                     {1, 1, -1},
                                                                     {1, -1, 1},
                                                                     {1, -1, -1}}};

// Our data on a dConvex geom made by HullGeomStore; nullptr for any other.
const HullGeomData* hull_geom_data(dGeomID geom) noexcept;

// The arrays ODE's dConvex points into and the collider data, for one hull
// (a closed, outward-oriented TriangleMesh, convex_hull.hpp). Like ODE's
// trimesh data it must outlive the geoms made from it.
class HullGeomStore {
 public:
  // `trimeshes` must outlive the store.
  HullGeomStore(std::shared_ptr<const TriangleMesh> hull, std::span<const TrimeshTree> trimeshes);
  HullGeomStore(const HullGeomStore&) = delete;
  HullGeomStore& operator=(const HullGeomStore&) = delete;

  // A new dConvex geom in no space, owned by the caller (dGeomDestroy).
  // Its frame is the hull's frame moved to center_Shape() (ODE's dConvex
  // wants its origin inside): place it at X_WorldShape * translation(center).
  dGeomID create_geom();
  const Vector3& center_Shape() const noexcept { return center_Shape_; }

 private:
  std::shared_ptr<const TriangleMesh> hull_;
  Vector3 center_Shape_ = Vector3::Zero();  // vertex mean: inside the hull
  std::vector<Vector3> vertices_Center_;    // the hull's, about center_Shape_
  std::vector<std::uint32_t> neighbour_begin_;
  std::vector<std::uint32_t> neighbours_;
  // ODE's view of the geom: the hull's bounding box (create_geom()).
  std::vector<dReal> planes_;  // a, b, c, d per face: a x + b y + c z = d, outward
  std::vector<dReal> points_;
  std::vector<unsigned> polygons_;  // per face: 4, then its corner indices
  HullGeomData data_;
};

}  // namespace planner::models
