// Mesh-hull geoms, the triangle tree and the hull-trimesh collider (see
// hull_colliders.hpp).
#include "planner/models/hull_colliders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "convex_support.hpp"

namespace planner::models {

namespace {

constexpr std::uint32_t kLeafTriangles = 4;

// Up to `capacity` contacts, the deepest kept when more come.
class ContactSink {
 public:
  ContactSink(dContactGeom* contacts, int capacity, int skip)
      : contacts_(contacts), capacity_(capacity), skip_(skip) {}

  void add(const ConvexContact& found, dGeomID o1, dGeomID o2, int triangle) {
    int slot = count_;
    if (count_ == capacity_) {
      slot = 0;
      for (int i = 1; i < count_; ++i) {
        if (at(i)->depth < at(slot)->depth) {
          slot = i;
        }
      }
      if (at(slot)->depth >= found.depth_m) {
        return;
      }
    } else {
      ++count_;
    }
    dContactGeom* contact = at(slot);
    write_contact(found, o1, o2, contact);
    contact->side2 = triangle;
  }
  int count() const { return count_; }

 private:
  dContactGeom* at(int i) const {
    return reinterpret_cast<dContactGeom*>(reinterpret_cast<char*>(contacts_) +
                                           static_cast<std::ptrdiff_t>(i) * skip_);
  }
  dContactGeom* contacts_;
  int capacity_;
  int skip_;
  int count_ = 0;
};

// True when a slab of the hull's 26-sided bound separates it from the
// triangle (corners in the hull's geom frame).
bool outside_slabs(const HullGeomData& hull, const std::array<Vector3, 3>& corners_Hull) {
  for (std::size_t axis = 0; axis < kSlabAxes.size(); ++axis) {
    const Vector3 direction(kSlabAxes[axis][0], kSlabAxes[axis][1], kSlabAxes[axis][2]);
    const double a = direction.dot(corners_Hull[0]);
    const double b = direction.dot(corners_Hull[1]);
    const double c = direction.dot(corners_Hull[2]);
    if (std::min({a, b, c}) > hull.slab_high[axis] || std::max({a, b, c}) < hull.slab_low[axis]) {
      return true;
    }
  }
  return false;
}

// The hull against one triangle (world frame); nullopt when apart.
std::optional<ConvexContact> hull_triangle_contact(const ConvexShape& hull,
                                                   const std::array<Vector3, 3>& corners,
                                                   bool verdict_only) {
  Vector3 normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
  const double area2 = normal.norm();
  if (!(area2 > 1e-18)) {
    return std::nullopt;  // degenerate triangle: its neighbours cover it
  }
  normal /= area2;
  // How far the hull reaches below the triangle's plane (one support
  // point): above it means apart, the cheapest rejection there is.
  const double plane = normal.dot(corners[0]);
  const double face_depth = plane - normal.dot(support_point(hull, -normal));
  if (face_depth < 0.0) {
    return std::nullopt;
  }
  ConvexShape triangle;
  triangle.type = ConvexShape::Type::hull;
  triangle.points_Shape = corners;
  triangle.center_Shape = (corners[0] + corners[1] + corners[2]) / 3.0;
  const std::optional<MprPenetration> mpr = mpr_penetration(hull, triangle);
  if (!mpr) {
    return std::nullopt;
  }
  ConvexContact contact{mpr->position_m, normal, face_depth};
  if (verdict_only) {
    return contact;
  }
  // The face normal unless MPR's direction is clearly shallower
  // (hull_colliders.hpp). MPR's direction is not refined here (a compass
  // search per touching triangle made contacts() 3x slower than OPCODE's
  // trimesh-trimesh on deep overlaps); its depth is h along it, so never
  // shallower than the pair's true penetration.
  const double other_depth = penetration_along(hull, triangle, mpr->separating);
  if (face_depth > other_depth + kFaceNormalPreference_m) {
    contact.normal = -mpr->separating;
    contact.depth_m = std::max(0.0, other_depth);
  }
  return contact;
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) : mesh_(mesh) {
  const std::size_t count = mesh_.triangles.size();
  if (count == 0) {
    return;
  }
  std::vector<Vector3> centroids(count);
  for (std::size_t t = 0; t < count; ++t) {
    const auto& tri = mesh_.triangles[t];
    centroids[t] =
        (mesh_.vertices_m[tri[0]] + mesh_.vertices_m[tri[1]] + mesh_.vertices_m[tri[2]]) / 3.0;
  }
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.reserve(2 * count / kLeafTriangles + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(count), centroids);
}

void TriangleBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                        const std::vector<Vector3>& centroids) {
  Vector3 low = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 high = -low;
  Vector3 centroid_low = low;
  Vector3 centroid_high = high;
  for (std::uint32_t i = begin; i < end; ++i) {
    for (const std::uint32_t vertex : mesh_.triangles[order_[i]]) {
      low = low.cwiseMin(mesh_.vertices_m[vertex]);
      high = high.cwiseMax(mesh_.vertices_m[vertex]);
    }
    centroid_low = centroid_low.cwiseMin(centroids[order_[i]]);
    centroid_high = centroid_high.cwiseMax(centroids[order_[i]]);
  }
  nodes_[node].low = low;
  nodes_[node].high = high;
  if (end - begin <= kLeafTriangles) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis = 0;
  (centroid_high - centroid_low).maxCoeff(&axis);
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
      [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  build(left, begin, middle, centroids);
  build(left + 1, middle, end, centroids);
}

void tight_world_bounds(dGeomID geom, const ConvexShape& shape, Vector3& low,
                        Vector3& high) noexcept {
  const HullGeomData* data = hull_geom_data(geom);
  if (data == nullptr || shape.type != ConvexShape::Type::hull) {
    dReal aabb[6];
    dGeomGetAABB(geom, aabb);
    low = Vector3(aabb[0], aabb[2], aabb[4]);
    high = Vector3(aabb[1], aabb[3], aabb[5]);
    return;
  }
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3 direction = Vector3::Unit(axis);
    const std::size_t k = 2 * static_cast<std::size_t>(axis);
    shape.support_hint = data->bound_hints[k];
    low[axis] = support_point(shape, -direction)[axis];
    data->bound_hints[k] = shape.support_hint;
    shape.support_hint = data->bound_hints[k + 1];
    high[axis] = support_point(shape, direction)[axis];
    data->bound_hints[k + 1] = shape.support_hint;
  }
  shape.support_hint = data->support_hint;
}

void keep_support_hint(dGeomID geom, const ConvexShape& shape) noexcept {
  if (const HullGeomData* data = hull_geom_data(geom)) {
    data->support_hint = shape.support_hint;
  }
}

const HullGeomData* hull_geom_data(dGeomID geom) noexcept {
  if (geom == nullptr || dGeomGetClass(geom) != dConvexClass) {
    return nullptr;
  }
  const auto* data = static_cast<const HullGeomData*>(dGeomGetData(geom));
  return data != nullptr && data->tag == HullGeomData::kTag ? data : nullptr;
}

HullGeomStore::HullGeomStore(std::shared_ptr<const TriangleMesh> hull,
                             std::span<const TrimeshTree> trimeshes)
    : hull_(std::move(hull)) {
  for (const Vector3& v : hull_->vertices_m) {
    center_Shape_ += v;
  }
  center_Shape_ /= static_cast<double>(std::max<std::size_t>(1, hull_->vertices_m.size()));
  for (const Vector3& v : hull_->vertices_m) {
    vertices_Center_.push_back(v - center_Shape_);
  }
  // The edge graph, for the support function's hill climbing.
  std::vector<std::vector<std::uint32_t>> adjacent(hull_->vertices_m.size());
  for (const auto& triangle : hull_->triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      adjacent[triangle[k]].push_back(triangle[(k + 1) % 3]);
      adjacent[triangle[k]].push_back(triangle[(k + 2) % 3]);
    }
  }
  neighbour_begin_.push_back(0);
  for (std::vector<std::uint32_t>& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    neighbours_.insert(neighbours_.end(), list.begin(), list.end());
    neighbour_begin_.push_back(static_cast<std::uint32_t>(neighbours_.size()));
  }
  for (std::size_t axis = 0; axis < kSlabAxes.size(); ++axis) {
    const Vector3 direction(kSlabAxes[axis][0], kSlabAxes[axis][1], kSlabAxes[axis][2]);
    data_.slab_low[axis] = std::numeric_limits<double>::infinity();
    data_.slab_high[axis] = -std::numeric_limits<double>::infinity();
    for (const Vector3& v : vertices_Center_) {
      data_.slab_low[axis] = std::min(data_.slab_low[axis], direction.dot(v));
      data_.slab_high[axis] = std::max(data_.slab_high[axis], direction.dot(v));
    }
  }
  // What ODE sees of the geom: the hull's bounding box (about the centre).
  // ODE uses a dConvex's points only for its AABB (every collider of the
  // class is ours), recomputed whenever a link moves: 8 corners instead of
  // up to 641 hull vertices (that loop was 8 % of a mesh-hand closing).
  const Vector3 low(data_.slab_low[0], data_.slab_low[1], data_.slab_low[2]);
  const Vector3 high(data_.slab_high[0], data_.slab_high[1], data_.slab_high[2]);
  for (unsigned corner = 0; corner < 8; ++corner) {
    points_.insert(points_.end(), {(corner & 1u) != 0 ? high.x() : low.x(),
                                   (corner & 2u) != 0 ? high.y() : low.y(),
                                   (corner & 4u) != 0 ? high.z() : low.z()});
  }
  for (unsigned axis = 0; axis < 3; ++axis) {
    const unsigned b = 1u << ((axis + 1) % 3);
    const unsigned c = 1u << ((axis + 2) % 3);
    for (const bool upper : {false, true}) {
      const unsigned side = upper ? 1u << axis : 0u;
      // Counter-clockwise seen from outside: (b, c) turns positively about
      // +axis, so the lower face runs the other way.
      std::array<unsigned, 4> face = {side, side | b, side | b | c, side | c};
      if (!upper) {
        std::swap(face[1], face[3]);
      }
      Vector3 normal = Vector3::Zero();
      normal[axis] = upper ? 1.0 : -1.0;
      planes_.insert(planes_.end(),
                     {normal.x(), normal.y(), normal.z(), upper ? high[axis] : -low[axis]});
      polygons_.insert(polygons_.end(), {4u, face[0], face[1], face[2], face[3]});
    }
  }
  data_.neighbour_begin = neighbour_begin_;
  data_.neighbours = neighbours_;
  data_.vertices_Shape = vertices_Center_;
  data_.center_Shape = Vector3::Zero();
  data_.trimeshes = trimeshes;
}

dGeomID HullGeomStore::create_geom() {
  const dGeomID geom =
      dCreateConvex(nullptr, planes_.data(), 6, points_.data(), 8, polygons_.data());
  dGeomSetData(geom, &data_);
  return geom;
}

int hull_trimesh_collider(dGeomID o1, dGeomID o2, int flags, dContactGeom* contacts, int skip) {
  const int capacity = flags & 0xffff;
  const HullGeomData* data = hull_geom_data(o1);
  ConvexShape hull;
  if (capacity < 1 || data == nullptr || !shape_of_geom(o1, hull)) {
    return 0;
  }
  const bool verdict_only = (static_cast<unsigned>(flags) & CONTACTS_UNIMPORTANT) != 0U;
  ContactSink sink(contacts, verdict_only ? 1 : capacity, skip);
  // The hull's own world box (six support points, a few climbing steps
  // each), tighter than ODE's AABB of its bounding box.
  Vector3 low_World;
  Vector3 high_World;
  tight_world_bounds(o1, hull, low_World, high_World);
  const Pose X_WorldMesh = pose_of_geom(o2);
  const Matrix3& R = X_WorldMesh.linear();
  const Pose X_HullWorld = hull.X_WorldShape.inverse();
  // Returns false to stop (a verdict found).
  auto test = [&](const std::array<Vector3, 3>& corners, int triangle) {
    const Vector3 low = corners[0].cwiseMin(corners[1]).cwiseMin(corners[2]);
    const Vector3 high = corners[0].cwiseMax(corners[1]).cwiseMax(corners[2]);
    if ((low.array() > high_World.array()).any() || (high.array() < low_World.array()).any() ||
        outside_slabs(*data, {X_HullWorld * corners[0], X_HullWorld * corners[1],
                              X_HullWorld * corners[2]})) {
      return true;
    }
    const std::optional<ConvexContact> found = hull_triangle_contact(hull, corners, verdict_only);
    if (found) {
      sink.add(*found, o1, o2, triangle);
    }
    return !(found && verdict_only);
  };
  const TriangleBvh* bvh = nullptr;
  for (const TrimeshTree& tree : data->trimeshes) {
    if (tree.geom == o2) {
      bvh = tree.bvh;
    }
  }
  if (bvh != nullptr) {
    // The hull's world box in the mesh frame: centre and half-extents
    // rotated (|R^T| h bounds the rotated box).
    const Vector3 centre =
        R.transpose() * (0.5 * (low_World + high_World) - X_WorldMesh.translation());
    const Vector3 half = R.transpose().cwiseAbs() * (0.5 * (high_World - low_World));
    const TriangleMesh& mesh = bvh->mesh();
    bvh->visit_overlapping(centre - half, centre + half, [&](std::uint32_t t) {
      const auto& tri = mesh.triangles[t];
      const std::array<Vector3, 3> corners = {X_WorldMesh * mesh.vertices_m[tri[0]],
                                              X_WorldMesh * mesh.vertices_m[tri[1]],
                                              X_WorldMesh * mesh.vertices_m[tri[2]]};
      return test(corners, static_cast<int>(t));
    });
  } else {
    const int triangles = dGeomTriMeshGetTriangleCount(o2);
    for (int t = 0; t < triangles; ++t) {
      dVector3 v[3];
      dGeomTriMeshGetTriangle(o2, t, &v[0], &v[1], &v[2]);  // world frame
      std::array<Vector3, 3> corners;
      for (int k = 0; k < 3; ++k) {
        corners[static_cast<std::size_t>(k)] = Vector3(v[k][0], v[k][1], v[k][2]);
      }
      if (!test(corners, t)) {
        break;
      }
    }
  }
  keep_support_hint(o1, hull);
  return sink.count();
}

}  // namespace planner::models
