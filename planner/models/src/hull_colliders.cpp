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

Pose pose_of_geom(dGeomID geom) {
  const dReal* position = dGeomGetPosition(geom);
  const dReal* rotation = dGeomGetRotation(geom);  // row-major 3x4
  Pose X = Pose::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      X.linear()(row, col) = rotation[4 * row + col];
    }
    X.translation()[row] = position[row];
  }
  return X;
}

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
  // The face normal unless another direction is clearly shallower
  // (hull_colliders.hpp); MPR's direction is refined only then.
  Vector3 separating = mpr->separating;
  double other_depth = penetration_along(hull, triangle, separating);
  if (face_depth <= other_depth + kFaceNormalPreference_m) {
    return contact;
  }
  refine_direction(hull, triangle, separating, other_depth);
  if (face_depth > other_depth + kFaceNormalPreference_m) {
    contact.normal = -separating;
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
    points_.insert(points_.end(), {v.x() - center_Shape_.x(), v.y() - center_Shape_.y(),
                                   v.z() - center_Shape_.z()});
  }
  for (const auto& triangle : hull_->triangles) {
    const Vector3& a = vertices_Center_[triangle[0]];
    const Vector3 normal =
        (vertices_Center_[triangle[1]] - a).cross(vertices_Center_[triangle[2]] - a).normalized();
    planes_.insert(planes_.end(), {normal.x(), normal.y(), normal.z(), normal.dot(a)});
    polygons_.insert(polygons_.end(), {3u, triangle[0], triangle[1], triangle[2]});
  }
  data_.vertices_Shape = vertices_Center_;
  data_.center_Shape = Vector3::Zero();
  data_.trimeshes = trimeshes;
}

dGeomID HullGeomStore::create_geom() {
  const dGeomID geom = dCreateConvex(
      nullptr, planes_.data(), static_cast<unsigned>(hull_->triangles.size()), points_.data(),
      static_cast<unsigned>(hull_->vertices_m.size()), polygons_.data());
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
  const bool verdict_only = (flags & CONTACTS_UNIMPORTANT) != 0;
  ContactSink sink(contacts, verdict_only ? 1 : capacity, skip);
  dReal aabb[6];
  dGeomGetAABB(o1, aabb);
  const Vector3 low_World(aabb[0], aabb[2], aabb[4]);
  const Vector3 high_World(aabb[1], aabb[3], aabb[5]);
  const Pose X_WorldMesh = pose_of_geom(o2);
  const Matrix3& R = X_WorldMesh.linear();
  // Returns false to stop (a verdict found).
  auto test = [&](const std::array<Vector3, 3>& corners, int triangle) {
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
      const Vector3 low = corners[0].cwiseMin(corners[1]).cwiseMin(corners[2]);
      const Vector3 high = corners[0].cwiseMax(corners[1]).cwiseMax(corners[2]);
      if ((low.array() > high_World.array()).any() || (high.array() < low_World.array()).any()) {
        continue;
      }
      if (!test(corners, t)) {
        break;
      }
    }
  }
  return sink.count();
}

}  // namespace planner::models
