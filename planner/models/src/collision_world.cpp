// ODE geoms for the object, obstacles and hand links; the collision queries.
#include "planner/models/collision_world.hpp"

#include <ode/ode.h>

#include <stdexcept>

#include "planner/models/hull_colliders.hpp"
#include "planner/models/ode_cache_warm_up.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/primitives.hpp"

namespace planner::models {
namespace {

// The contact count in dCollide's flags (ODE's NUMC_MASK, in an internal
// header).
constexpr int kContactCountMask = 0xffff;

// Trimesh data must outlive its geoms; ODE keeps pointers into these arrays.
struct TriMeshStore {
  std::vector<dReal> vertices;
  std::vector<dTriIndex> indices;
  dTriMeshDataID data = nullptr;
  // For the hull colliders (world meshes only, when the hand has hulls).
  std::unique_ptr<TriangleBvh> bvh;

  explicit TriMeshStore(const TriangleMesh& mesh, bool with_bvh = false) {
    if (with_bvh) {
      bvh = std::make_unique<TriangleBvh>(mesh);
    }
    for (const auto& v : mesh.vertices_m) {
      vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
    }
    for (const auto& t : mesh.triangles) {
      indices.insert(indices.end(), {t[0], t[1], t[2]});
    }
    data = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(data, vertices.data(), 3 * sizeof(dReal),
                                static_cast<int>(mesh.vertices_m.size()), indices.data(),
                                static_cast<int>(indices.size()), 3 * sizeof(dTriIndex));
  }
  ~TriMeshStore() { dGeomTriMeshDataDestroy(data); }
  TriMeshStore(const TriMeshStore&) = delete;
  TriMeshStore& operator=(const TriMeshStore&) = delete;
};

void place(dGeomID geom, const Pose& X_ObjectGeom) {
  const Vector3& p = X_ObjectGeom.translation();
  dGeomSetPosition(geom, p.x(), p.y(), p.z());
  dMatrix3 rotation;
  const Matrix3 r = X_ObjectGeom.linear();
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      rotation[row * 4 + column] = r(row, column);
    }
    rotation[row * 4 + 3] = 0.0;
  }
  dGeomSetRotation(geom, rotation);
}

bool aabbs_overlap(dGeomID a, dGeomID b) {
  dReal first[6];
  dReal second[6];
  dGeomGetAABB(a, first);
  dGeomGetAABB(b, second);
  return first[0] <= second[1] && second[0] <= first[1] && first[2] <= second[3] &&
         second[2] <= first[3] && first[4] <= second[5] && second[4] <= first[5];
}

}  // namespace

struct CollisionWorld::Impl {
  struct LinkGeom {
    int link;
    dGeomID geom;
    Pose X_LinkGeom;
  };
  struct OtherGeom {
    dGeomID geom;
    CollisionContact::Other kind;
    int index;
  };

  CollisionWorldOptions options;
  std::vector<std::unique_ptr<TriMeshStore>> meshes;
  std::vector<std::unique_ptr<HullGeomStore>> hulls;
  // The world's trimeshes with their trees, for the hull colliders; filled
  // before any hull geom takes a span of it.
  std::vector<TrimeshTree> trimesh_trees;
  std::vector<OtherGeom> world;  // object first, then obstacles
  std::vector<LinkGeom> link_geoms;
  std::vector<std::pair<int, int>> link_geom_range;  // per link: [first, last)
  std::vector<std::pair<int, int>> self_pairs;
  std::vector<dContactGeom> buffer;
  std::size_t obstacles = 0;

  dGeomID trimesh(const TriangleMesh& mesh, bool with_bvh = false) {
    meshes.push_back(std::make_unique<TriMeshStore>(mesh, with_bvh));
    const dGeomID geom = dCreateTriMesh(nullptr, meshes.back()->data, nullptr, nullptr, nullptr);
    if (with_bvh) {
      trimesh_trees.push_back({geom, meshes.back()->bvh.get()});
    }
    return geom;
  }

  ~Impl() {
    for (auto& geom : link_geoms) {
      dGeomDestroy(geom.geom);
    }
    for (auto& geom : world) {
      dGeomDestroy(geom.geom);
    }
  }

  void place_links(std::span<const Pose> X_ObjectLink) {
    for (auto& geom : link_geoms) {
      place(geom.geom, X_ObjectLink[static_cast<std::size_t>(geom.link)] * geom.X_LinkGeom);
    }
  }

  // Collides every geom of link `link` with `other`; calls sink(contact geom)
  // and stops early when sink returns false.
  template <typename Sink>
  bool collide_link(int link, dGeomID other, int flags, Sink&& sink) {
    const auto [first, last] = link_geom_range[static_cast<std::size_t>(link)];
    for (int g = first; g < last; ++g) {
      const dGeomID geom = link_geoms[static_cast<std::size_t>(g)].geom;
      if (!aabbs_overlap(geom, other)) {
        continue;
      }
      // ODE 0.16's box-box and capsule-box colliders return no contact for
      // many deeply penetrating poses when asked with CONTACTS_UNIMPORTANT
      // (a box sunk 1-15 mm into the table: 440 of 648 orientations missed;
      // tests/models/collision_world_test, HandCollidesAgreesWithContacts),
      // so the flag is kept only where a trimesh is involved, whose colliders
      // honour it (it lets them stop at the first triangle), and for mesh
      // hulls, whose colliders (ours) give the same verdict either way.
      const auto honours_unimportant = [](dGeomID candidate) {
        const int type = dGeomGetClass(candidate);
        return type == dTriMeshClass || type == dConvexClass;
      };
      const int pair_flags = honours_unimportant(geom) || honours_unimportant(other)
                                 ? flags
                                 : (flags & kContactCountMask);
      int count = 0;
      {
        const std::lock_guard<PriorityInheritanceMutex> lock(ode_global_mutex());
        count = dCollide(geom, other, pair_flags, buffer.data(), sizeof(dContactGeom));
      }
      for (int c = 0; c < count; ++c) {
        if (!sink(buffer[static_cast<std::size_t>(c)])) {
          return false;
        }
      }
    }
    return true;
  }

  template <typename Sink>
  void run(std::span<const Pose> X_ObjectLink, LinkMask links, int flags, Sink&& sink) {
    place_links(X_ObjectLink);
    const std::size_t link_count = link_geom_range.size();
    for (std::size_t link = 0; link < link_count; ++link) {
      if ((links & (LinkMask{1} << link)) == 0) {
        continue;
      }
      for (const auto& other : world) {
        auto tagged = [&](const dContactGeom& c) {
          return sink(static_cast<int>(link), other.kind, other.index, c);
        };
        if (!collide_link(static_cast<int>(link), other.geom, flags, tagged)) {
          return;
        }
      }
    }
    if (!options.check_self_collision) {
      return;
    }
    for (const auto& [a, b] : self_pairs) {
      const bool a_in = (links & (LinkMask{1} << a)) != 0;
      const bool b_in = (links & (LinkMask{1} << b)) != 0;
      if (!a_in && !b_in) {
        continue;
      }
      const int link = a_in ? a : b;
      const int partner = a_in ? b : a;
      const auto [first, last] = link_geom_range[static_cast<std::size_t>(partner)];
      for (int g = first; g < last; ++g) {
        auto tagged = [&](const dContactGeom& c) {
          return sink(link, CollisionContact::Other::link, partner, c);
        };
        if (!collide_link(link, link_geoms[static_cast<std::size_t>(g)].geom, flags, tagged)) {
          return;
        }
      }
    }
  }
};

CollisionWorld::CollisionWorld(const HandModel& hand, const ObjectModel& object,
                               CollisionWorldOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (hand.link_count() > 64) {
    throw std::runtime_error("collision world: hand '" + hand.name() + "' has more than 64 links");
  }
  if (options.max_contacts_per_pair < 1) {
    throw std::invalid_argument("collision world: max_contacts_per_pair must be >= 1");
  }
  // Grow this thread's OPCODE buffers now, so contacts() and collides()
  // allocate nothing later, whichever thread (stage 1 or a tester) owns it.
  warm_up_ode_trimesh_caches(object.mesh);
  if (options.include_obstacles) {
    for (const Obstacle& obstacle : object.obstacles) {
      if (obstacle.shape == Obstacle::Shape::cylinder) {
        warm_up_ode_trimesh_caches(make_cylinder(obstacle.radius_m, obstacle.height_m));
      }
    }
  }
  Impl& impl = *impl_;
  impl.options = options;
  impl.buffer.resize(static_cast<std::size_t>(options.max_contacts_per_pair));
  bool hand_has_hulls = false;
  for (const Link& link : hand.links()) {
    for (const CollisionShape& shape : link.shapes) {
      hand_has_hulls = hand_has_hulls || (shape.type == CollisionShape::Type::mesh && shape.hull);
    }
  }
  const bool use_hulls = hand_has_hulls && options.mesh_links == MeshLinkCollision::convex_hull;
  const dGeomID object_geom = impl.trimesh(object.mesh, use_hulls);
  // Not OPCODE's temporal coherence for box links (dGeomTriMeshEnableTC):
  // 8 % fewer closing instructions, but its per-box caches of touched
  // triangles grow whenever a box meets more triangles than before, so the
  // queries would allocate after warm-up (collision_world_test caught it).
  place(object_geom, Pose::Identity());
  impl.world.push_back({object_geom, CollisionContact::Other::object, -1});
  if (options.include_obstacles) {
    for (std::size_t i = 0; i < object.obstacles.size(); ++i) {
      const Obstacle& obstacle = object.obstacles[i];
      dGeomID geom = nullptr;
      if (obstacle.shape == Obstacle::Shape::box) {
        geom = dCreateBox(nullptr, obstacle.box_size_m.x(), obstacle.box_size_m.y(),
                          obstacle.box_size_m.z());
      } else {
        geom = impl.trimesh(make_cylinder(obstacle.radius_m, obstacle.height_m), use_hulls);
      }
      place(geom, obstacle.X_ObjectObstacle);
      impl.world.push_back({geom, CollisionContact::Other::obstacle, static_cast<int>(i)});
      ++impl.obstacles;
    }
  }
  for (std::size_t link = 0; link < hand.link_count(); ++link) {
    const int first = static_cast<int>(impl.link_geoms.size());
    for (const CollisionShape& shape : hand.links()[link].shapes) {
      dGeomID geom = nullptr;
      Pose X_LinkGeom = shape.X_LinkShape;
      switch (shape.type) {
        case CollisionShape::Type::box:
          geom =
              dCreateBox(nullptr, shape.box_size_m.x(), shape.box_size_m.y(), shape.box_size_m.z());
          break;
        case CollisionShape::Type::sphere:
          geom = dCreateSphere(nullptr, shape.radius_m);
          break;
        case CollisionShape::Type::cylinder:
          geom = dCreateCylinder(nullptr, shape.radius_m, shape.length_m);
          break;
        case CollisionShape::Type::capsule:
          geom = dCreateCapsule(nullptr, shape.radius_m, shape.length_m);
          break;
        case CollisionShape::Type::mesh:
          if (use_hulls && shape.hull) {
            impl.hulls.push_back(std::make_unique<HullGeomStore>(shape.hull, impl.trimesh_trees));
            geom = impl.hulls.back()->create_geom();
            X_LinkGeom =
                shape.X_LinkShape * Eigen::Translation3d(impl.hulls.back()->center_Shape());
          } else {
            geom = impl.trimesh(*shape.mesh);
          }
          break;
      }
      impl.link_geoms.push_back({static_cast<int>(link), geom, X_LinkGeom});
    }
    impl.link_geom_range.emplace_back(first, static_cast<int>(impl.link_geoms.size()));
  }
  impl.self_pairs = hand.self_collision_pairs();
}

CollisionWorld::~CollisionWorld() = default;

std::size_t CollisionWorld::obstacle_count() const noexcept {
  return impl_->obstacles;
}

bool CollisionWorld::hand_collides(std::span<const Pose> X_ObjectLink, LinkMask links) noexcept {
  if (X_ObjectLink.size() != impl_->link_geom_range.size()) {
    return false;
  }
  bool hit = false;
  impl_->run(X_ObjectLink, links, static_cast<int>(1u | CONTACTS_UNIMPORTANT),
             [&](int, CollisionContact::Other, int, const dContactGeom&) {
               hit = true;
               return false;
             });
  return hit;
}

std::size_t CollisionWorld::contacts(std::span<const Pose> X_ObjectLink, LinkMask links,
                                     std::span<CollisionContact> out, bool* truncated) noexcept {
  if (truncated != nullptr) {
    *truncated = false;
  }
  if (X_ObjectLink.size() != impl_->link_geom_range.size()) {
    return 0;
  }
  std::size_t written = 0;
  impl_->run(X_ObjectLink, links, impl_->options.max_contacts_per_pair,
             [&](int link, CollisionContact::Other kind, int index, const dContactGeom& c) {
               if (written == out.size()) {
                 if (truncated != nullptr) {
                   *truncated = true;
                 }
                 return false;
               }
               CollisionContact& contact = out[written++];
               contact.position_m = Vector3(c.pos[0], c.pos[1], c.pos[2]);
               contact.normal = Vector3(c.normal[0], c.normal[1], c.normal[2]);
               contact.depth_m = c.depth;
               contact.link = link;
               contact.other = kind;
               contact.other_index = index;
               return true;
             });
  return written;
}

LinkMask subtree_links(const HandModel& hand, int link) noexcept {
  LinkMask mask = 0;
  for (std::size_t i = 0; i < hand.link_count(); ++i) {
    for (int walk = static_cast<int>(i); walk >= 0;
         walk = hand.links()[static_cast<std::size_t>(walk)].parent_link) {
      if (walk == link) {
        mask |= LinkMask{1} << i;
        break;
      }
    }
  }
  return mask;
}

}  // namespace planner::models
