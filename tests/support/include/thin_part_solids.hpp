// Thin-part test solids (rings, plates, L-plates, thin-walled cups) with an
// analytic penetration depth, and a dense-grid measure of how deep a placed
// hand's link volumes reach into one. The oracle the validity tests judge the
// planner by: it shares no code with the planner's collision, distance-field
// or validity paths (closed-form geometry, plain grid sampling).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "planner/models/hand_model.hpp"
#include "planner/models/link_volume_points.hpp"
#include "planner/models/primitives.hpp"

namespace thin_part {

using planner::Pose;
using planner::Vector3;

struct Solid {
  enum class Kind { ring, plate, l_plate, cup };
  Kind kind = Kind::ring;
  std::string name;
  // ring: major radius a, tube radius b. plate: size (a, b, c). l_plate: a
  // base b wide and a wall a high, both c thick and a long (see l_section).
  // cup: outer radius a, wall and bottom b thick, height c.
  double a = 0.0, b = 0.0, c = 0.0;

  // Depth of p inside the solid: > 0 inside, minus the distance outside.
  // Exact for the ring, plate and L-plate; for the cup a 1-Lipschitz bound
  // with the right sign (exact inside its wall and bottom).
  double depth_m(const Vector3& p) const {
    switch (kind) {
      case Kind::ring: {
        const double radial = std::hypot(p.x(), p.y()) - a;
        return b - std::hypot(radial, p.z());
      }
      case Kind::plate:
        return box_depth(p, Vector3(a, b, c));
      case Kind::l_plate:
        return l_depth(p);
      case Kind::cup: {
        // Wall: a - b <= r <= a, 0 <= z <= c; bottom: r <= a, 0 <= z <= b.
        const double r = std::hypot(p.x(), p.y());
        const double wall = std::min({a - r, r - (a - b), p.z(), c - p.z()});
        const double bottom = std::min({a - r, p.z(), b - p.z()});
        return std::max(wall, bottom);
      }
    }
    return 0.0;
  }

  planner::models::TriangleMesh mesh() const {
    using namespace planner::models;
    switch (kind) {
      case Kind::ring:
        return make_torus(a, b, 64, 32);
      case Kind::plate:
        return make_box(Vector3(a, b, c));
      case Kind::l_plate:
        return l_mesh();
      case Kind::cup: {
        // Closed lathe profile (r, z) from the bottom pole, up the outside,
        // over the rim and down the inside to the inner pole.
        const std::vector<std::pair<double, double>> profile = {{0.0, 0.0}, {a, 0.0},   {a, c},
                                                                {a - b, c}, {a - b, b}, {0.0, b}};
        return make_lathe(profile, 64);
      }
    }
    return {};
  }

 private:
  // The L-plate: the L-shaped section below (y, z), extruded along x over
  // [-a/2, a/2]; base b wide and c thick, wall c thick and a high.
  std::array<Eigen::Vector2d, 6> l_section() const {
    return {Eigen::Vector2d(-0.5 * b, 0.0),  Eigen::Vector2d(0.5 * b, 0.0),
            Eigen::Vector2d(0.5 * b, a),     Eigen::Vector2d(0.5 * b - c, a),
            Eigen::Vector2d(0.5 * b - c, c), Eigen::Vector2d(-0.5 * b, c)};
  }

  double l_depth(const Vector3& p) const {
    const Eigen::Vector2d q(p.y(), p.z());
    const auto section = l_section();
    double edge_distance = 1e9;
    for (std::size_t i = 0; i < section.size(); ++i) {
      const Eigen::Vector2d& u = section[i];
      const Eigen::Vector2d& v = section[(i + 1) % section.size()];
      const double t = std::clamp((q - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
      edge_distance = std::min(edge_distance, (q - (u + t * (v - u))).norm());
    }
    const bool in_base = std::abs(q.x()) <= 0.5 * b && q.y() >= 0.0 && q.y() <= c;
    const bool in_wall = q.x() >= 0.5 * b - c && q.x() <= 0.5 * b && q.y() >= 0.0 && q.y() <= a;
    const bool in_section = in_base || in_wall;
    const double along = 0.5 * a - std::abs(p.x());
    if (in_section && along >= 0.0) {
      return std::min(edge_distance, along);
    }
    const double outside_section = in_section ? 0.0 : edge_distance;
    const double outside_along = std::max(0.0, -along);
    return -std::hypot(outside_section, outside_along);
  }

  planner::models::TriangleMesh l_mesh() const {
    planner::models::TriangleMesh mesh;
    const auto section = l_section();
    for (double x : {-0.5 * a, 0.5 * a}) {
      for (const Eigen::Vector2d& v : section)
        mesh.vertices_m.emplace_back(x, v.x(), v.y());
    }
    // Caps: a fan from the reflex corner (index 4) covers the L exactly.
    for (std::uint32_t i : {5u, 0u, 1u, 2u}) {
      const std::uint32_t j = i == 5u ? 0u : i + 1u;
      mesh.triangles.push_back({4u, j, i});
      mesh.triangles.push_back({10u, 6u + i, 6u + j});
    }
    for (std::uint32_t i = 0; i < 6; ++i) {
      const std::uint32_t j = (i + 1) % 6;
      mesh.triangles.push_back({i, j, 6u + j});
      mesh.triangles.push_back({i, 6u + j, 6u + i});
    }
    // Orient outward whichever way the section runs: flip on negative volume.
    double volume6 = 0.0;
    for (const auto& t : mesh.triangles) {
      volume6 += mesh.vertices_m[t[0]].dot(mesh.vertices_m[t[1]].cross(mesh.vertices_m[t[2]]));
    }
    if (volume6 < 0.0) {
      for (auto& t : mesh.triangles)
        std::swap(t[1], t[2]);
    }
    return mesh;
  }

  static double box_depth(const Vector3& p, const Vector3& size) {
    const Vector3 q = 0.5 * size - p.cwiseAbs();
    if (q.minCoeff() >= 0.0) {
      return q.minCoeff();
    }
    return -q.cwiseMin(0.0).norm();
  }
};

// The ten thin-part solids of the validity tests: rings of 10-20 mm tube
// radius, plates 10-30 mm thick, an L-plate, a thin-walled cup.
inline std::vector<Solid> standard_solids() {
  using Kind = Solid::Kind;
  return {
      {Kind::ring, "ring_r10", 0.045, 0.010, 0.0},
      {Kind::ring, "ring_r15", 0.050, 0.015, 0.0},
      {Kind::ring, "ring_r20", 0.060, 0.020, 0.0},
      {Kind::plate, "plate_10", 0.16, 0.12, 0.010},
      {Kind::plate, "plate_20", 0.14, 0.10, 0.020},
      {Kind::plate, "plate_30", 0.12, 0.10, 0.030},
      {Kind::l_plate, "l_plate_20", 0.12, 0.12, 0.020},
      {Kind::cup, "cup_wall_4", 0.040, 0.004, 0.100},
  };
}

// Deepest point of the hand's link volumes inside `solid`: every shape is
// sampled on a grid of `spacing_m` through its whole volume
// (planner/models/link_volume_points.hpp), so the figure is exact to within
// about spacing_m. Returns the depth and the worst link.
struct Penetration {
  double depth_m = 0.0;
  int link = -1;
};

inline Penetration deepest_link_point(const planner::models::HandModel& hand,
                                      std::span<const Pose> X_ObjectLink, const Solid& solid,
                                      double spacing_m = 0.0005) {
  Penetration worst;
  planner::models::for_each_link_volume_point(
      hand, X_ObjectLink, spacing_m,
      [&](const Pose& X_ObjectShape, double radius_m) {
        // depth is 1-Lipschitz: a shape this far out cannot reach deeper.
        return solid.depth_m(X_ObjectShape.translation()) + radius_m > worst.depth_m;
      },
      [&](int link, const Vector3& p_Object) {
        const double d = solid.depth_m(p_Object);
        if (d > worst.depth_m) {
          worst.depth_m = d;
          worst.link = link;
        }
      });
  return worst;
}

}  // namespace thin_part
