// libccd MPR narrow phase and its ODE colliders (see convex_penetration.hpp).
#include "planner/models/convex_penetration.hpp"

#include <ccd/ccd.h>
#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "convex_support.hpp"
#include "planner/models/hull_colliders.hpp"

namespace planner::models {

namespace {

Vector3 to_vector(const ccd_vec3_t* v) {
  return Vector3(v->v[0], v->v[1], v->v[2]);
}

void from_vector(const Vector3& v, ccd_vec3_t* out) {
  out->v[0] = v.x();
  out->v[1] = v.y();
  out->v[2] = v.z();
}

}  // namespace

// The point of `shape` farthest along `direction` (world frame).
Vector3 support_point(const ConvexShape& shape, const Vector3& direction_World) noexcept {
  const Matrix3 R = shape.X_WorldShape.linear();
  const Vector3 d = R.transpose() * direction_World;  // shape frame
  const double norm = d.norm();
  Vector3 p = Vector3::Zero();
  switch (shape.type) {
    case ConvexShape::Type::sphere:
      if (norm > 0.0) {
        p = shape.radius_m * d / norm;
      }
      break;
    case ConvexShape::Type::capsule:
      p.z() = (d.z() >= 0.0 ? 0.5 : -0.5) * shape.length_m;
      if (norm > 0.0) {
        p += shape.radius_m * d / norm;
      }
      break;
    case ConvexShape::Type::cylinder: {
      p.z() = (d.z() >= 0.0 ? 0.5 : -0.5) * shape.length_m;
      const double radial = std::hypot(d.x(), d.y());
      if (radial > 0.0) {
        p.x() = shape.radius_m * d.x() / radial;
        p.y() = shape.radius_m * d.y() / radial;
      }
      break;
    }
    case ConvexShape::Type::box:
      for (int i = 0; i < 3; ++i) {
        p[i] = (d[i] >= 0.0 ? 0.5 : -0.5) * shape.box_size_m[i];
      }
      break;
    case ConvexShape::Type::hull: {
      const std::span<const Vector3> points = shape.points_Shape;
      if (shape.neighbours.empty() || shape.neighbour_begin.size() != points.size() + 1) {
        // Brute force (triangles, hulls without their graph).
        double best = -std::numeric_limits<double>::infinity();
        for (const Vector3& vertex : points) {
          const double along = vertex.dot(d);
          if (along > best) {
            best = along;
            p = vertex;
          }
        }
        break;
      }
      // Hill climbing on the edge graph from the last support vertex (MPR
      // and the refinement ask for nearby directions in turn): a few steps
      // of a vertex's ~6 neighbours instead of all of a 641-vertex hull.
      std::uint32_t at = shape.support_hint < points.size() ? shape.support_hint : 0;
      double best = points[at].dot(d);
      for (std::size_t step = 0; step < points.size(); ++step) {
        const std::uint32_t from = at;
        for (std::uint32_t k = shape.neighbour_begin[from]; k < shape.neighbour_begin[from + 1];
             ++k) {
          const std::uint32_t next = shape.neighbours[k];
          const double along = points[next].dot(d);
          if (along > best) {
            best = along;
            at = next;
          }
        }
        if (at == from) {
          break;
        }
      }
      shape.support_hint = at;
      p = points[at];
      break;
    }
  }
  return shape.X_WorldShape * p;
}

namespace {

void ccd_support(const void* object, const ccd_vec3_t* direction, ccd_vec3_t* out) {
  from_vector(support_point(*static_cast<const ConvexShape*>(object), to_vector(direction)), out);
}

void ccd_center(const void* object, ccd_vec3_t* out) {
  const auto* shape = static_cast<const ConvexShape*>(object);
  from_vector(shape->X_WorldShape * shape->center_Shape, out);
}

}  // namespace

Vector3 difference_support(const ConvexShape& a, const ConvexShape& b, const Vector3& n) noexcept {
  return support_point(a, n) - support_point(b, -n);
}

double penetration_along(const ConvexShape& a, const ConvexShape& b,
                         const Vector3& separating) noexcept {
  return separating.dot(difference_support(a, b, separating));
}

// MPR's depth is measured along the direction its portal converged to from
// the centres' line, which for off-centre contacts is not the minimum one
// (tilted by up to ~45 deg, depth over by up to ~40 % against ODE's exact
// sphere-box collider on 0.2-3 mm contacts). The minimum translation
// distance is min over unit n of h(n) = n . support(n) of the difference.
// h is continuous but not smooth where flat faces meet edges (boxes,
// cylinder caps: the support point is not unique there), so a compass
// search on the sphere finds its minimum near MPR's direction: try turns
// of +-step about axes across n, take the best, halve the step when
// none helps (eight turns: four stall at the rim, where h is not smooth).
// Bounded (at most 8 x 80 support pairs per start), no allocation.
void refine_direction(const ConvexShape& a, const ConvexShape& b, Vector3& n,
                      double& depth) noexcept {
  double h = n.dot(difference_support(a, b, n));
  double step = 0.3;
  for (int iteration = 0; iteration < 80 && step > 1e-6; ++iteration) {
    const Vector3 t1 = n.unitOrthogonal();
    const Vector3 t2 = n.cross(t1);
    const double tangent = std::tan(step);
    Vector3 best_n = n;
    double best_h = h;
    const Vector3 d1 = (t1 + t2) * std::sqrt(0.5);
    const Vector3 d2 = (t1 - t2) * std::sqrt(0.5);
    for (const Vector3& turn :
         {t1, Vector3(-t1), t2, Vector3(-t2), d1, Vector3(-d1), d2, Vector3(-d2)}) {
      const Vector3 trial = (n + tangent * turn).normalized();
      const double trial_h = trial.dot(difference_support(a, b, trial));
      if (trial_h < best_h) {
        best_h = trial_h;
        best_n = trial;
      }
    }
    if (best_h < h) {
      n = best_n;
      h = best_h;
    } else {
      step *= 0.5;
    }
  }
  depth = h;
}

namespace {

// ODE's collider signature (collision.h dColliderFn), for every pair of
// shapes shape_of_geom() knows.
int convex_collider(dGeomID o1, dGeomID o2, int flags, dContactGeom* contact, int /*skip*/) {
  if ((flags & 0xffff) < 1) {
    return 0;
  }
  ConvexShape a;
  ConvexShape b;
  if (!shape_of_geom(o1, a) || !shape_of_geom(o2, b)) {
    return 0;
  }
  if (a.type == ConvexShape::Type::hull || b.type == ConvexShape::Type::hull) {
    // A mesh hull's own box is much tighter than the AABB ODE's pair test
    // used (of its bounding box, hull_colliders.hpp): most pairs end here.
    Vector3 low_a;
    Vector3 high_a;
    Vector3 low_b;
    Vector3 high_b;
    tight_world_bounds(o1, a, low_a, high_a);
    tight_world_bounds(o2, b, low_b, high_b);
    if ((low_a.array() > high_b.array()).any() || (low_b.array() > high_a.array()).any()) {
      return 0;
    }
  }
  // CONTACTS_UNIMPORTANT (hand_collides): the verdict is MPR's either way,
  // so the depth refinement is skipped.
  std::optional<ConvexContact> found;
  if ((static_cast<unsigned>(flags) & CONTACTS_UNIMPORTANT) != 0U) {
    if (const std::optional<MprPenetration> mpr = mpr_penetration(a, b)) {
      found = ConvexContact{mpr->position_m, -mpr->separating, mpr->depth_m};
    }
  } else {
    found = convex_penetration(a, b);
  }
  keep_support_hint(o1, a);
  keep_support_hint(o2, b);
  if (!found) {
    return 0;
  }
  write_contact(*found, o1, o2, contact);
  return 1;
}

}  // namespace

bool shape_of_geom(dGeomID geom, ConvexShape& shape) noexcept {
  shape.X_WorldShape = pose_of_geom(geom);
  shape.center_Shape = Vector3::Zero();
  dReal radius = 0.0;
  dReal length = 0.0;
  switch (dGeomGetClass(geom)) {
    case dSphereClass:
      shape.type = ConvexShape::Type::sphere;
      shape.radius_m = dGeomSphereGetRadius(geom);
      return true;
    case dCapsuleClass:
      shape.type = ConvexShape::Type::capsule;
      dGeomCapsuleGetParams(geom, &radius, &length);
      shape.radius_m = radius;
      shape.length_m = length;
      return true;
    case dCylinderClass:
      shape.type = ConvexShape::Type::cylinder;
      dGeomCylinderGetParams(geom, &radius, &length);
      shape.radius_m = radius;
      shape.length_m = length;
      return true;
    case dBoxClass: {
      shape.type = ConvexShape::Type::box;
      dVector3 size;
      dGeomBoxGetLengths(geom, size);
      shape.box_size_m = Vector3(size[0], size[1], size[2]);
      return true;
    }
    case dConvexClass: {
      const HullGeomData* hull = hull_geom_data(geom);
      if (hull == nullptr) {
        return false;
      }
      shape.type = ConvexShape::Type::hull;
      shape.points_Shape = hull->vertices_Shape;
      shape.center_Shape = hull->center_Shape;
      shape.neighbour_begin = hull->neighbour_begin;
      shape.neighbours = hull->neighbours;
      shape.support_hint = hull->support_hint;
      return true;
    }
    default:
      return false;
  }
}

void write_contact(const ConvexContact& found, dGeomID o1, dGeomID o2,
                   dContactGeom* contact) noexcept {
  for (int i = 0; i < 3; ++i) {
    contact->pos[i] = found.position_m[i];
    contact->normal[i] = found.normal[i];
  }
  contact->pos[3] = 0.0;
  contact->normal[3] = 0.0;
  contact->depth = found.depth_m;
  contact->g1 = o1;
  contact->g2 = o2;
  contact->side1 = -1;
  contact->side2 = -1;
}

std::optional<MprPenetration> mpr_penetration(const ConvexShape& a, const ConvexShape& b) noexcept {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccd_support;
  ccd.support2 = ccd_support;
  ccd.center1 = ccd_center;
  ccd.center2 = ccd_center;
  // Bounded (real-time): MPR converges in a few tens of iterations on these
  // shapes; the tolerance is far below the closing's 0.1 mm resolution.
  ccd.max_iterations = 200;
  ccd.mpr_tolerance = 1e-9;
  ccd_real_t depth = 0.0;
  ccd_vec3_t direction;
  ccd_vec3_t position;
  if (ccdMPRPenetration(&a, &b, &ccd, &depth, &direction, &position) != 0) {
    return std::nullopt;
  }
  // libccd: moving b along `direction` by depth separates the two.
  Vector3 separating = to_vector(&direction);
  const double norm = separating.norm();
  if (!(norm > 0.0) || !std::isfinite(depth)) {
    return std::nullopt;
  }
  return MprPenetration{to_vector(&position), separating / norm, std::max(0.0, depth)};
}

std::optional<ConvexContact> convex_penetration(const ConvexShape& a,
                                                const ConvexShape& b) noexcept {
  const std::optional<MprPenetration> mpr = mpr_penetration(a, b);
  if (!mpr) {
    return std::nullopt;
  }
  Vector3 separating = mpr->separating;
  // h has a local minimum per flat face of the difference (a cylinder's
  // caps, a box's faces), so the search starts from MPR's direction, the
  // centres' line and, per cylinder, both cap normals and the side's normal
  // toward the other shape, per box its six face normals; the smallest
  // depth wins (as a separating-axis test compares faces).
  double refined_depth = mpr->depth_m;
  refine_direction(a, b, separating, refined_depth);
  const Vector3 centres = b.X_WorldShape * b.center_Shape - a.X_WorldShape * a.center_Shape;
  std::array<Vector3, 19> starts;
  std::size_t start_count = 0;
  starts[start_count++] = centres;
  for (const ConvexShape* shape : {&a, &b}) {
    if (shape->type == ConvexShape::Type::box) {
      for (int axis = 0; axis < 3; ++axis) {
        starts[start_count++] = shape->X_WorldShape.linear().col(axis);
        starts[start_count++] = -shape->X_WorldShape.linear().col(axis);
      }
    }
    if (shape->type != ConvexShape::Type::cylinder) {
      continue;
    }
    const Vector3 axis = shape->X_WorldShape.linear().col(2);
    starts[start_count++] = axis;
    starts[start_count++] = -axis;
    starts[start_count++] = centres - centres.dot(axis) * axis;  // the side, outward from a
  }
  for (std::size_t i = 0; i < start_count; ++i) {
    if (!(starts[i].norm() > 1e-12)) {
      continue;
    }
    Vector3 n = starts[i].normalized();
    double h = 0.0;
    refine_direction(a, b, n, h);
    if (h < refined_depth) {
      refined_depth = h;
      separating = n;
    }
  }
  ConvexContact contact;
  contact.depth_m = std::max(0.0, refined_depth);  // h along the normal reported
  contact.normal = -separating;                    // into a: moving a against b's way out
  contact.position_m = mpr->position_m;
  return contact;
}

void register_convex_colliders() noexcept {
  dSetColliderOverride(dCylinderClass, dSphereClass, convex_collider);
  dSetColliderOverride(dCylinderClass, dCapsuleClass, convex_collider);
  dSetColliderOverride(dCylinderClass, dCylinderClass, convex_collider);
  // Mesh-link hulls (dConvex, hull_colliders.hpp) against every primitive
  // and each other; ODE's own convex colliders are replaced.
  for (const int other : {dSphereClass, dBoxClass, dCapsuleClass, dCylinderClass, dConvexClass}) {
    dSetColliderOverride(dConvexClass, other, convex_collider);
  }
  dSetColliderOverride(dConvexClass, dTriMeshClass, hull_trimesh_collider);
}

}  // namespace planner::models
