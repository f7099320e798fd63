// The mesh-hull colliders through dCollide, table-driven: a hull (of a
// 40 x 20 x 10 mm box mesh, centred) against every shape the loader and
// the collision world make - sphere, box, capsule, cylinder, another hull,
// a trimesh with and without its tree - touching (10 um), separated and
// penetrating, with depths and normals known from the geometry; and no
// allocation in any of them.
#include "planner/models/hull_colliders.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "planner/models/convex_hull.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"
#include "test_support/allocation_counter.hpp"

namespace planner::models {
namespace {

const Vector3 kHullSize(0.04, 0.02, 0.01);

void place(dGeomID geom, const Vector3& at, const Matrix3& R = Matrix3::Identity()) {
  dGeomSetPosition(geom, at.x(), at.y(), at.z());
  dMatrix3 rotation;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      rotation[4 * row + col] = R(row, col);
    }
    rotation[4 * row + 3] = 0.0;
  }
  dGeomSetRotation(geom, rotation);
}

Matrix3 about(const Vector3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Trimesh data and geoms kept alive for the whole table.
class Shapes {
 public:
  Shapes() {
    hull_mesh_ = std::make_shared<const TriangleMesh>(convex_hull(make_box(kHullSize), "box"));
    // A 100 mm cube as the object trimesh, and its tree.
    cube_ = make_box(Vector3(0.1, 0.1, 0.1));
    for (const Vector3& v : cube_.vertices_m) {
      vertices_.insert(vertices_.end(), {v.x(), v.y(), v.z()});
    }
    for (const auto& t : cube_.triangles) {
      indices_.insert(indices_.end(), {t[0], t[1], t[2]});
    }
    data_ = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(data_, vertices_.data(), 3 * sizeof(dReal),
                                static_cast<int>(cube_.vertices_m.size()), indices_.data(),
                                static_cast<int>(indices_.size()), 3 * sizeof(dTriIndex));
    tree_ = std::make_unique<TriangleBvh>(cube_);
    with_tree_ = dCreateTriMesh(nullptr, data_, nullptr, nullptr, nullptr);
    without_tree_ = dCreateTriMesh(nullptr, data_, nullptr, nullptr, nullptr);
    trees_ = {TrimeshTree{with_tree_, tree_.get()}};
    store_ = std::make_unique<HullGeomStore>(hull_mesh_, trees_);
    other_store_ = std::make_unique<HullGeomStore>(hull_mesh_, trees_);
  }
  ~Shapes() {
    dGeomDestroy(with_tree_);
    dGeomDestroy(without_tree_);
    dGeomTriMeshDataDestroy(data_);
  }
  Shapes(const Shapes&) = delete;
  Shapes& operator=(const Shapes&) = delete;

  HullGeomStore& hull() { return *store_; }
  HullGeomStore& other_hull() { return *other_store_; }
  dGeomID with_tree() const { return with_tree_; }
  dGeomID without_tree() const { return without_tree_; }

 private:
  std::shared_ptr<const TriangleMesh> hull_mesh_;
  TriangleMesh cube_;
  std::vector<dReal> vertices_;
  std::vector<dTriIndex> indices_;
  dTriMeshDataID data_ = nullptr;
  std::unique_ptr<TriangleBvh> tree_;
  dGeomID with_tree_ = nullptr;
  dGeomID without_tree_ = nullptr;
  std::vector<TrimeshTree> trees_;
  std::unique_ptr<HullGeomStore> store_;
  std::unique_ptr<HullGeomStore> other_store_;
};

struct Case {
  std::string name;
  dGeomID other;  // destroyed by the test unless it is a shared trimesh
  bool owned;     // the test destroys `other`
  // Where `other` goes (the trimeshes are shared between cases).
  Vector3 at;
  Matrix3 R_other;
  Matrix3 R_hull;  // the hull sits at the origin, turned by this
  double depth_m;  // < 0: separated
  Vector3 normal;  // into the hull (moving it along the normal separates)
};

// Gaps and depths along one axis: the hull's half-size there plus the
// other shape's, minus the overlap.
std::vector<Case> cases(Shapes& shapes) {
  const double hx = 0.5 * kHullSize.x();
  const double hz = 0.5 * kHullSize.z();
  const Matrix3 I = Matrix3::Identity();
  std::vector<Case> table;
  const auto add = [&](const std::string& name, dGeomID geom, bool owned, const Vector3& at,
                       const Matrix3& R_other, double depth, const Vector3& normal,
                       const Matrix3& R_hull = Matrix3::Identity()) {
    table.push_back({name, geom, owned, at, R_other, R_hull, depth, normal});
  };
  for (const double overlap : {0.002, 1e-5, -0.0005}) {
    const std::string kind =
        overlap > 1e-4 ? "penetrating" : (overlap > 0.0 ? "touching" : "separated");
    const double depth = overlap > 0.0 ? overlap : -1.0;
    // Sphere r 10 mm above the top face.
    add("sphere on top, " + kind, dCreateSphere(nullptr, 0.01), true,
        Vector3(0.005, 0.002, hz + 0.01 - overlap), I, depth, -Vector3::UnitZ());
    // The table: a 200 x 200 x 20 mm box under the bottom face.
    add("table box below, " + kind, dCreateBox(nullptr, 0.2, 0.2, 0.02), true,
        Vector3(0.01, 0, -hz - 0.01 + overlap), I, depth, Vector3::UnitZ());
    // The hull turned 90 deg about x (its 20 mm side now vertical) on the
    // table: the half-height is 10 mm.
    add("table box below a turned hull, " + kind, dCreateBox(nullptr, 0.2, 0.2, 0.02), true,
        Vector3(0, 0, -0.01 - 0.01 + overlap), I, depth, Vector3::UnitZ(),
        about(Vector3::UnitX(), std::numbers::pi / 2));
    // Capsule r 5 mm along y, above the top face.
    add("capsule across the top, " + kind, dCreateCapsule(nullptr, 0.005, 0.03), true,
        Vector3(-0.01, 0, hz + 0.005 - overlap), about(Vector3::UnitX(), std::numbers::pi / 2),
        depth, -Vector3::UnitZ());
    // Cylinder r 10 mm along z beside the +x end face.
    add("cylinder beside the end, " + kind, dCreateCylinder(nullptr, 0.01, 0.03), true,
        Vector3(hx + 0.01 - overlap, 0.003, 0), I, depth, -Vector3::UnitX());
    // Another hull (self-collision) end to end along x.
    add("hull end to end, " + kind, shapes.other_hull().create_geom(), true,
        Vector3(2 * hx - overlap, 0.004, 0.001), I, depth, -Vector3::UnitX());
    // The 100 mm cube trimesh below (the object), with and without its tree.
    for (const bool tree : {true, false}) {
      add(std::string("cube trimesh below") + (tree ? "" : " (no tree)") + ", " + kind,
          tree ? shapes.with_tree() : shapes.without_tree(), false,
          Vector3(0.02, 0.01, -hz - 0.05 + overlap), I, depth, Vector3::UnitZ());
    }
  }
  return table;
}

class HullColliders : public ::testing::Test {
 protected:
  OdeThreadScope ode;
  Shapes shapes;
};

TEST_F(HullColliders, EveryShapePairGivesTheDepthAndNormalOfTheGeometry) {
  const dGeomID hull = shapes.hull().create_geom();
  for (const Case& c : cases(shapes)) {
    SCOPED_TRACE(c.name);
    place(hull, Vector3::Zero(), c.R_hull);
    place(c.other, c.at, c.R_other);
    std::array<dContactGeom, 8> contacts{};
    const int count = dCollide(hull, c.other, 8, contacts.data(), sizeof(dContactGeom));
    std::array<dContactGeom, 1> verdict{};
    const int verdict_count = dCollide(hull, c.other, static_cast<int>(1u | CONTACTS_UNIMPORTANT),
                                       verdict.data(), sizeof(dContactGeom));
    // hand_collides asks the second way; it must agree with contacts().
    EXPECT_EQ(verdict_count > 0, count > 0);
    if (c.depth_m < 0.0) {
      EXPECT_EQ(count, 0);
    } else {
      ASSERT_GE(count, 1);
      for (int i = 0; i < count; ++i) {
        const dContactGeom& contact = contacts[static_cast<std::size_t>(i)];
        const Vector3 normal(contact.normal[0], contact.normal[1], contact.normal[2]);
        EXPECT_EQ(contact.g1, hull);
        EXPECT_NEAR(contact.depth, c.depth_m, 2e-5) << "contact " << i;
        EXPECT_GT(normal.dot(c.normal), 0.999) << "contact " << i << ": " << normal.transpose();
      }
      // The reverse order: ODE swaps the geoms and flips the normal.
      const int reverse = dCollide(c.other, hull, 8, contacts.data(), sizeof(dContactGeom));
      ASSERT_GE(reverse, 1);
      EXPECT_EQ(contacts[0].g1, c.other);
      EXPECT_GT(Vector3(contacts[0].normal[0], contacts[0].normal[1], contacts[0].normal[2])
                    .dot(-c.normal),
                0.999);
    }
    if (c.owned) {
      dGeomDestroy(c.other);
    }
  }
  dGeomDestroy(hull);
}

TEST_F(HullColliders, ATrimeshGivesOneContactPerTouchingTriangleUpToTheCountAsked) {
  // The hull's bottom face (40 x 20 mm) 1 mm into the cube's top face, over
  // one of the two top triangles' shared diagonal: both triangles touch.
  const dGeomID hull = shapes.hull().create_geom();
  place(hull, Vector3::Zero());
  place(shapes.with_tree(), Vector3(0, 0, -0.005 - 0.05 + 0.001));
  std::array<dContactGeom, 8> contacts{};
  EXPECT_EQ(dCollide(hull, shapes.with_tree(), 8, contacts.data(), sizeof(dContactGeom)), 2);
  EXPECT_NE(contacts[0].side2, contacts[1].side2);  // the triangle indices
  EXPECT_EQ(dCollide(hull, shapes.with_tree(), 1, contacts.data(), sizeof(dContactGeom)), 1);
  dGeomDestroy(hull);
}

TEST_F(HullColliders, AnEdgeContactFromTheSideTakesTheSideNormal) {
  // The hull beside the cube's +x face, 0.2 mm into it, its bottom 5 mm
  // below the cube's top: against the top triangles the face normal would
  // say 5 mm deep and up; the shallow way out is -x... into the hull, +x.
  const dGeomID hull = shapes.hull().create_geom();
  place(hull, Vector3::Zero());
  place(shapes.with_tree(), Vector3(-0.02 - 0.05 + 0.0002, 0, -0.005 + 0.005 - 0.05 + 0.005));
  std::array<dContactGeom, 8> contacts{};
  const int count = dCollide(hull, shapes.with_tree(), 8, contacts.data(), sizeof(dContactGeom));
  ASSERT_GE(count, 1);
  for (int i = 0; i < count; ++i) {
    const dContactGeom& contact = contacts[static_cast<std::size_t>(i)];
    EXPECT_LT(contact.depth, 0.0005) << i;
    EXPECT_GT(contact.normal[0], 0.99) << i;
  }
  dGeomDestroy(hull);
}

TEST_F(HullColliders, CollidingAllocatesNothing) {
  const dGeomID hull = shapes.hull().create_geom();
  std::vector<Case> table = cases(shapes);
  std::array<dContactGeom, 8> contacts{};
  std::size_t found = 0;
  {
    const test_support::AllocationScope counter;
    for (const Case& c : table) {
      place(hull, Vector3::Zero(), c.R_hull);
      place(c.other, c.at, c.R_other);
      found += static_cast<std::size_t>(
          dCollide(hull, c.other, 8, contacts.data(), sizeof(dContactGeom)));
      found += static_cast<std::size_t>(dCollide(hull, c.other,
                                                 static_cast<int>(1u | CONTACTS_UNIMPORTANT),
                                                 contacts.data(), sizeof(dContactGeom)));
    }
    EXPECT_EQ(counter.allocations(), 0u);
  }
  EXPECT_GT(found, 10u);
  for (const Case& c : table) {
    if (c.owned) {
      dGeomDestroy(c.other);
    }
  }
  dGeomDestroy(hull);
}

}  // namespace
}  // namespace planner::models
