// ODE lift test (see lift_test.hpp).
#include "planner/closing/lift_test.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#include "planner/closing/lift_contact_surface.hpp"
#include "planner/models/ode_thread.hpp"

namespace planner::closing {

namespace {

constexpr int kMaxContactsPerPair = 8;
constexpr unsigned kStepArenaReserveBytes = 1U << 20U;

// What a geom is, for the collision callback.
struct GeomTag {
  int link = -1;  // -1: the object
};

void set_rotation(dReal* ode_rotation, const Matrix3& R) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      ode_rotation[r * 4 + c] = R(r, c);
    }
    ode_rotation[r * 4 + 3] = 0.0;
  }
}

// The finger a link belongs to: its ancestor just below the palm; -1 for the
// palm side (the palm and the links above it).
int finger_of(const models::HandModel& hand, int link) {
  int finger = -1;
  for (int at = link; at >= 0 && at != hand.palm_link();
       at = hand.links()[static_cast<std::size_t>(at)].parent_link) {
    finger = at;
  }
  return finger;
}

Eigen::Vector3d unit_direction(int index) {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  direction[index / 2] = index % 2 == 0 ? 1.0 : -1.0;
  return direction;
}

}  // namespace

// The ODE world of one LiftTest, built once (see lift_test.hpp) and the
// per-run scratch, sized once.
struct LiftTest::World {
  // Per link that can move: its body and the hinge to its parent (or the
  // world); the palm side has neither (static geoms).
  struct LinkBody {
    dBodyID body = nullptr;
    dJointID hinge = nullptr;
  };
  struct StaticGeom {
    dGeomID geom = nullptr;
    std::size_t link = 0;
    std::size_t shape = 0;
  };
  struct DrivenHinge {
    dJointID hinge = nullptr;
    double sign = 0.0;  // closing direction
    double torque_nm = 0.0;
    double closing_speed_rad_s = 0.0;
  };
  struct BodyState {
    std::array<dReal, 3> position{};
    std::array<dReal, 4> quaternion{};
    std::array<dReal, 3> linear_velocity{};
    std::array<dReal, 3> angular_velocity{};
  };

  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  dTriMeshDataID mesh_data = nullptr;
  dBodyID object_body = nullptr;
  std::vector<double> vertices;  // ODE keeps pointers into these
  std::vector<dTriIndex> indices;
  GeomTag object_tag{-1};
  std::vector<GeomTag> link_tags;
  std::vector<LinkBody> links;
  std::vector<StaticGeom> static_geoms;
  dGeomID object_geom = nullptr;
  std::vector<int> finger_of_link;
  std::vector<double> closing_torque_nm;  // per joint, fixed by the hand
  Vector3 center_Object = Vector3::Zero();

  // Per-run scratch (sized here, refilled by run()).
  std::vector<double> joints;
  std::vector<Pose> X_ObjectLink;
  std::vector<double> torque_sign;    // per joint: closing direction, 0 locked
  std::vector<double> closing_speed;  // per joint
  std::vector<std::uint8_t> dynamic;  // per link
  std::vector<std::uint8_t> touching;
  std::vector<std::uint8_t> finger_touching;
  std::vector<DrivenHinge> driven;
  std::vector<dBodyID> bodies;  // the object, then the dynamic link bodies
  std::vector<BodyState> squeezed_bodies;
  std::vector<std::pair<dReal, dReal>> squeezed_stops;

  // Collision callback state.
  const GraspContactModel* contact_model = nullptr;
  const LiftTestConfig* config = nullptr;
  double max_depth_m = 0.0;
  bool measure_only = false;
  // ODE's global random generator as this test left it (QuickStep reorders
  // constraints with it).
  unsigned long random_seed = 0;

  World(const models::HandModel& hand, const models::ObjectModel& object,
        const LiftTestConfig& config, double object_mass_kg);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  static void near_callback(void* data, dGeomID a, dGeomID b);
  // Drops the trimesh's temporal-coherence caches of the pairs it met, as a
  // fresh world has none. What is left of earlier runs is the order of the
  // simple space's geom list (a moved geom goes to its front), which orders
  // the contacts: runs of a reused test differ from a fresh test's in the
  // last bits (microns on lift_test_test.cpp's grasps), which can tip a
  // grasp at a limit (the bench at dddb4fa, seeds on: 3 of 157 first-shown
  // grasps held by the planner's check dropped in the bench's own LiftTest).
  void forget_history() noexcept;
  void collide_measuring() noexcept;
  void step(double time_step_s) noexcept;
};

LiftTest::World::World(const models::HandModel& hand, const models::ObjectModel& object,
                       const LiftTestConfig& lift_config, double object_mass_kg)
    : center_Object(object.mass.center_of_mass_m) {
  const std::size_t link_count = hand.link_count();
  const std::size_t joint_count = hand.joint_count();
  // assign, not resize: GCC 12's -O3 (the cross build) sees a null
  // dereference in resize's value-initialisation that cannot happen.
  joints.assign(joint_count, 0.0);
  X_ObjectLink.assign(link_count, Pose::Identity());
  torque_sign.assign(joint_count, 0.0);
  closing_speed.assign(joint_count, 0.0);
  dynamic.assign(link_count, 0);
  touching.assign(link_count, 0);
  finger_touching.assign(link_count, 0);
  driven.reserve(link_count);
  bodies.reserve(link_count + 1);
  squeezed_bodies.reserve(link_count + 1);
  squeezed_stops.reserve(link_count);
  links.assign(link_count, LinkBody{});
  link_tags.assign(link_count, GeomTag{});
  finger_of_link.assign(link_count, -1);
  closing_torque_nm.assign(joint_count, 0.0);
  for (std::size_t j = 0; j < joint_count; ++j) {
    closing_torque_nm[j] = lift_config.joint_torque_nm.value_or(hand.joint_closing_torque_nm(j));
  }
  // Joints some DOF closes: the links they carry (and their descendants)
  // can move in some run; the rest of the hand is static in every run.
  std::vector<std::uint8_t> drivable_joint(joint_count, 0);
  for (const models::Dof& dof : hand.dofs()) {
    if (dof.closing_velocity_per_s == 0.0) {
      continue;
    }
    for (const models::JointCoupling& coupling : dof.joints) {
      drivable_joint[static_cast<std::size_t>(coupling.joint)] = 1;
    }
  }
  std::vector<std::uint8_t> can_move(link_count, 0);
  for (std::size_t link = 0; link < link_count; ++link) {
    const models::Link& description = hand.links()[link];
    const bool own =
        description.joint >= 0 && drivable_joint[static_cast<std::size_t>(description.joint)] != 0;
    const bool parent = description.parent_link >= 0 &&
                        can_move[static_cast<std::size_t>(description.parent_link)] != 0;
    can_move[link] = own || parent ? 1 : 0;
    link_tags[link].link = static_cast<int>(link);
    finger_of_link[link] = finger_of(hand, static_cast<int>(link));
  }

  world = dWorldCreate();
  space = dSimpleSpaceCreate(nullptr);
  contact_group = dJointGroupCreate(0);
  dWorldSetERP(world, lift_config.joint_erp);
  dWorldSetCFM(world, lift_config.joint_cfm);
  dWorldSetQuickStepNumIterations(world, lift_config.solver_iterations);
  dWorldSetContactSurfaceLayer(world, lift_config.contact_surface_layer_m);

  vertices.reserve(object.mesh.vertices_m.size() * 3);
  for (const Vector3& vertex : object.mesh.vertices_m) {
    for (int i = 0; i < 3; ++i) {
      vertices.push_back(vertex[i] - center_Object[i]);
    }
  }
  indices.reserve(object.mesh.triangles.size() * 3);
  for (const auto& triangle : object.mesh.triangles) {
    for (const std::uint32_t index : triangle) {
      indices.push_back(static_cast<dTriIndex>(index));
    }
  }
  const double density = object_mass_kg / std::max(object.mass.volume_m3, 1e-9);
  const Matrix3 inertia = object.mass.inertia_per_density_m5 * density;
  object_body = dBodyCreate(world);
  dMass object_mass;
  dMassSetParameters(&object_mass, object_mass_kg, 0, 0, 0, inertia(0, 0), inertia(1, 1),
                     inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2));
  dBodySetMass(object_body, &object_mass);
  mesh_data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(mesh_data, vertices.data(), 3 * sizeof(double),
                              static_cast<int>(object.mesh.vertices_m.size()), indices.data(),
                              static_cast<int>(indices.size()), 3 * sizeof(dTriIndex));
  object_geom = dCreateTriMesh(space, mesh_data, nullptr, nullptr, nullptr);
  dGeomSetBody(object_geom, object_body);
  dGeomSetData(object_geom, &object_tag);

  for (std::size_t link = 0; link < link_count; ++link) {
    const models::Link& description = hand.links()[link];
    // ODE wants the centre of mass at the body origin: the body frame is
    // the link frame moved to the first shape's centre (the hinge anchor is
    // given in world coordinates, so it stays at the joint).
    const Vector3 p_LinkBody = description.shapes.empty()
                                   ? Vector3::Zero()
                                   : Vector3(description.shapes.front().X_LinkShape.translation());
    if (can_move[link] != 0) {
      const dBodyID body = dBodyCreate(world);
      dMass mass;
      const double link_mass_kg =
          std::max(lift_config.finger_link_mass_kg,
                   description.joint >= 0
                       ? lift_config.finger_link_mass_per_torque_kg_per_nm *
                             closing_torque_nm[static_cast<std::size_t>(description.joint)]
                       : 0.0);
      if (!description.shapes.empty() &&
          description.shapes.front().type == models::CollisionShape::Type::box) {
        const Vector3& size = description.shapes.front().box_size_m;
        dMassSetBoxTotal(&mass, link_mass_kg, size.x(), size.y(), size.z());
      } else {
        dMassSetSphereTotal(&mass, link_mass_kg, 0.02);
      }
      dBodySetMass(body, &mass);
      dBodySetGravityMode(body, 0);
      // A link without its own joint (fixed to a moving parent) gets a
      // hinge locked at 0, as a locked joint does.
      links[link] = {body, dJointCreateHinge(world, nullptr)};
    }
    for (std::size_t s = 0; s < description.shapes.size(); ++s) {
      const models::CollisionShape& shape = description.shapes[s];
      dGeomID geom = nullptr;
      switch (shape.type) {
        case models::CollisionShape::Type::box:
          geom =
              dCreateBox(space, shape.box_size_m.x(), shape.box_size_m.y(), shape.box_size_m.z());
          break;
        case models::CollisionShape::Type::sphere:
          geom = dCreateSphere(space, shape.radius_m);
          break;
        case models::CollisionShape::Type::capsule:
          geom = dCreateCapsule(space, shape.radius_m, shape.length_m);
          break;
        case models::CollisionShape::Type::cylinder:
          geom = dCreateCylinder(space, shape.radius_m, shape.length_m);
          break;
        case models::CollisionShape::Type::mesh:
          break;  // imported meshes: not in the lift model (no current hand uses them)
      }
      if (geom == nullptr) {
        continue;
      }
      dGeomSetData(geom, &link_tags[link]);
      if (links[link].body != nullptr) {
        dGeomSetBody(geom, links[link].body);
        dMatrix3 rotation;
        set_rotation(rotation, shape.X_LinkShape.linear());
        dGeomSetOffsetRotation(geom, rotation);
        const Vector3 p_BodyShape = shape.X_LinkShape.translation() - p_LinkBody;
        dGeomSetOffsetPosition(geom, p_BodyShape.x(), p_BodyShape.y(), p_BodyShape.z());
      } else {
        static_geoms.push_back({geom, link, s});
      }
    }
  }
  // Pre-grow what ODE allocates while stepping, so a run allocates nothing
  // (lift_test.hpp): the contact joints' pool, to every hand geom touching
  // the object with kMaxContactsPerPair contacts at once, and QuickStep's
  // working arena, kept between steps and reserved here (it grows with the
  // constraint rows; 1 MiB is not derived, it is what the allocation test,
  // lift_test_test.cpp, shows enough for its grasps; a larger contact set
  // would grow the arena once).
  std::size_t hand_geoms = 0;
  for (const models::Link& description : hand.links()) {
    hand_geoms += description.shapes.size();
  }
  dContact pooled{};
  for (std::size_t c = 0; c < hand_geoms * kMaxContactsPerPair; ++c) {
    dJointCreateContact(world, contact_group, &pooled);
  }
  dJointGroupEmpty(contact_group);
  dWorldStepReserveInfo reserve{};
  reserve.struct_size = sizeof(reserve);
  reserve.reserve_factor = 1.2F;
  reserve.reserve_minimum = kStepArenaReserveBytes;
  dWorldSetStepMemoryReservationPolicy(world, &reserve);
  // One step now makes QuickStep allocate that arena here, not in the first
  // run (the planner's first hold check comes after arming). No contacts,
  // no gravity, hinges unattached: the bodies do not move, and run() poses
  // them anyway.
  dWorldSetGravity(world, 0.0, 0.0, 0.0);
  dWorldQuickStep(world, lift_config.time_step_s);
}

LiftTest::World::~World() {
  dJointGroupDestroy(contact_group);
  dSpaceDestroy(space);  // destroys its geoms
  dGeomTriMeshDataDestroy(mesh_data);
  dWorldDestroy(world);  // destroys bodies and joints
}

void LiftTest::World::near_callback(void* data, dGeomID a, dGeomID b) {
  auto& self = *static_cast<World*>(data);
  const auto* tag_a = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tag_b = static_cast<const GeomTag*>(dGeomGetData(b));
  if (tag_a == nullptr || tag_b == nullptr) {
    return;
  }
  // Only object-hand pairs: the hand is one rigid mechanism here.
  if ((tag_a->link < 0) == (tag_b->link < 0)) {
    return;
  }
  const int link = std::max(tag_a->link, tag_b->link);
  const auto link_index = static_cast<std::size_t>(link);
  std::array<dContactGeom, kMaxContactsPerPair> geoms{};
  // Under ode_global_mutex (step() and collide_measuring() hold it).
  const int count = dCollide(a, b, kMaxContactsPerPair, geoms.data(), sizeof(dContactGeom));
  for (int i = 0; i < count; ++i) {
    const dContactGeom& geom = geoms[static_cast<std::size_t>(i)];
    self.max_depth_m = std::max(self.max_depth_m, static_cast<double>(geom.depth));
    if (self.measure_only) {
      self.touching[link_index] = 1;
      continue;
    }
    dContact contact{};
    contact.geom = geom;
    const Vector3 p_Object(geom.pos[0], geom.pos[1], geom.pos[2]);
    contact.surface = lift_contact_surface(*self.contact_model, *self.config, link_index,
                                           self.X_ObjectLink[link_index].inverse() * p_Object);
    const dJointID joint = dJointCreateContact(self.world, self.contact_group, &contact);
    // A link this run does not move meets the object as the static world.
    const auto body_of = [&](dGeomID g) {
      const auto* tag = static_cast<const GeomTag*>(dGeomGetData(g));
      return tag->link >= 0 && self.dynamic[static_cast<std::size_t>(tag->link)] == 0
                 ? nullptr
                 : dGeomGetBody(g);
    };
    dJointAttach(joint, body_of(a), body_of(b));
  }
}

void LiftTest::World::forget_history() noexcept {
  dGeomTriMeshClearTCCache(object_geom);
}

void LiftTest::World::collide_measuring() noexcept {
  const std::lock_guard<PriorityInheritanceMutex> lock(models::ode_global_mutex());
  measure_only = true;
  dSpaceCollide(space, this, &World::near_callback);
  measure_only = false;
}

void LiftTest::World::step(double time_step_s) noexcept {
  const std::lock_guard<PriorityInheritanceMutex> lock(models::ode_global_mutex());
  dRandSetSeed(random_seed);
  dSpaceCollide(space, this, &World::near_callback);
  dWorldQuickStep(world, time_step_s);
  dJointGroupEmpty(contact_group);
  random_seed = dRandGetSeed();
}

LiftTest::LiftTest(const models::HandModel& hand, const models::ObjectModel& object,
                   const LiftTestConfig& config)
    : hand_(hand),
      config_(config),
      contact_model_(hand, config.contacts),
      object_mass_kg_(config.object_density_kg_per_m3.value_or(object.density_kg_per_m3) *
                      std::max(object.mass.volume_m3, 1e-9)),
      self_locking_(config.self_locking_fingers.value_or(hand.finger_drive().type ==
                                                         models::FingerDrive::Type::self_locking)),
      world_(std::make_unique<World>(hand, object, config_, object_mass_kg_)) {
  world_->contact_model = &contact_model_;
  world_->config = &config_;
}

LiftTest::~LiftTest() = default;

LiftTestResult LiftTest::run(const Pose& X_ObjectHand, std::span<const double> closed_dofs,
                             std::span<const double> breakaway_at) noexcept {
  World& w = *world_;
  LiftTestResult result;
  if (!hand_.dofs_to_joints(closed_dofs, breakaway_at, w.joints) ||
      !hand_.forward_kinematics_joints(w.joints, X_ObjectHand, w.X_ObjectLink)) {
    return result;
  }
  result.object_mass_kg = object_mass_kg_;
  result.self_locking = self_locking_;
  // Per joint: closing direction of its torque (0: locked) and closing speed.
  std::fill(w.torque_sign.begin(), w.torque_sign.end(), 0.0);
  std::fill(w.closing_speed.begin(), w.closing_speed.end(), 0.0);
  for (std::size_t d = 0; d < hand_.dof_count(); ++d) {
    const models::Dof& dof = hand_.dofs()[d];
    const bool broken = dof.type == models::Dof::Type::breakaway && d < breakaway_at.size() &&
                        std::isfinite(breakaway_at[d]);
    for (const models::JointCoupling& coupling : dof.joints) {
      const bool frozen = broken && coupling.freezes_on_breakaway;
      if (!frozen && dof.closing_velocity_per_s != 0.0) {
        const double rate =
            dof.closing_velocity_per_s * (broken ? coupling.ratio_after_breakaway : coupling.ratio);
        w.torque_sign[static_cast<std::size_t>(coupling.joint)] = rate > 0.0 ? 1.0 : -1.0;
        w.closing_speed[static_cast<std::size_t>(coupling.joint)] = std::abs(rate);
      }
    }
  }
  // A link is dynamic when its joint or an ancestor's is driven.
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    const models::Link& description = hand_.links()[link];
    const bool own =
        description.joint >= 0 && w.torque_sign[static_cast<std::size_t>(description.joint)] != 0.0;
    const bool parent = description.parent_link >= 0 &&
                        w.dynamic[static_cast<std::size_t>(description.parent_link)] != 0;
    w.dynamic[link] = own || parent ? 1 : 0;
  }

  w.forget_history();
  // Pose every body and static geom at the closed posture first: a hinge
  // takes its anchor, axis and zero angle from its bodies' poses.
  dBodySetPosition(w.object_body, w.center_Object.x(), w.center_Object.y(), w.center_Object.z());
  const dQuaternion identity = {1.0, 0.0, 0.0, 0.0};
  dBodySetQuaternion(w.object_body, identity);
  dBodySetLinearVel(w.object_body, 0.0, 0.0, 0.0);
  dBodySetAngularVel(w.object_body, 0.0, 0.0, 0.0);
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    const World::LinkBody& moving = w.links[link];
    if (moving.body == nullptr) {
      continue;
    }
    const models::Link& description = hand_.links()[link];
    const Pose& X_ObjectThis = w.X_ObjectLink[link];
    const Vector3 p_LinkBody = description.shapes.empty()
                                   ? Vector3::Zero()
                                   : Vector3(description.shapes.front().X_LinkShape.translation());
    const Vector3 p_ObjectBody = X_ObjectThis * p_LinkBody;
    dBodySetPosition(moving.body, p_ObjectBody.x(), p_ObjectBody.y(), p_ObjectBody.z());
    dMatrix3 rotation;
    set_rotation(rotation, X_ObjectThis.linear());
    dBodySetRotation(moving.body, rotation);
    dBodySetLinearVel(moving.body, 0.0, 0.0, 0.0);
    dBodySetAngularVel(moving.body, 0.0, 0.0, 0.0);
    if (w.dynamic[link] != 0) {
      dBodyEnable(moving.body);
    } else {
      dBodyDisable(moving.body);
    }
  }
  for (const World::StaticGeom& placed : w.static_geoms) {
    const models::CollisionShape& shape = hand_.links()[placed.link].shapes[placed.shape];
    const Pose X_ObjectShape = w.X_ObjectLink[placed.link] * shape.X_LinkShape;
    dMatrix3 rotation;
    set_rotation(rotation, X_ObjectShape.linear());
    dGeomSetRotation(placed.geom, rotation);
    dGeomSetPosition(placed.geom, X_ObjectShape.translation().x(), X_ObjectShape.translation().y(),
                     X_ObjectShape.translation().z());
  }
  w.driven.clear();
  w.bodies.clear();
  w.bodies.push_back(w.object_body);
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    const World::LinkBody& moving = w.links[link];
    if (moving.body == nullptr) {
      continue;
    }
    if (w.dynamic[link] == 0) {
      dJointAttach(moving.hinge, nullptr, nullptr);
      dJointDisable(moving.hinge);
      continue;
    }
    w.bodies.push_back(moving.body);
    const models::Link& description = hand_.links()[link];
    const Pose& X_ObjectThis = w.X_ObjectLink[link];
    const auto parent_link = description.parent_link;
    const dBodyID parent = parent_link >= 0 && w.dynamic[static_cast<std::size_t>(parent_link)] != 0
                               ? w.links[static_cast<std::size_t>(parent_link)].body
                               : nullptr;
    dJointEnable(moving.hinge);
    dJointAttach(moving.hinge, moving.body, parent);
    const Vector3 axis_Link = description.joint >= 0
                                  ? hand_.joints()[static_cast<std::size_t>(description.joint)].axis
                                  : Vector3::UnitZ();
    const Vector3 axis_Object = X_ObjectThis.linear() * axis_Link;
    dJointSetHingeAnchor(moving.hinge, X_ObjectThis.translation().x(),
                         X_ObjectThis.translation().y(), X_ObjectThis.translation().z());
    dJointSetHingeAxis(moving.hinge, axis_Object.x(), axis_Object.y(), axis_Object.z());
    const double sign =
        description.joint >= 0 ? w.torque_sign[static_cast<std::size_t>(description.joint)] : 0.0;
    // Widen first: ODE needs lo <= hi at every moment.
    dJointSetHingeParam(moving.hinge, dParamLoStop, -dInfinity);
    dJointSetHingeParam(moving.hinge, dParamHiStop, dInfinity);
    dJointSetHingeParam(moving.hinge, dParamVel, 0.0);
    dJointSetHingeParam(moving.hinge, dParamFMax, 0.0);
    if (sign == 0.0) {
      dJointSetHingeParam(moving.hinge, dParamLoStop, 0.0);
      dJointSetHingeParam(moving.hinge, dParamHiStop, 0.0);
      continue;
    }
    const auto joint_index = static_cast<std::size_t>(description.joint);
    const models::Joint& joint = hand_.joints()[joint_index];
    const double q = w.joints[joint_index];
    // The hinge angle counts from the closed posture.
    dJointSetHingeParam(moving.hinge, dParamLoStop, joint.lower - q);
    dJointSetHingeParam(moving.hinge, dParamHiStop, joint.upper - q);
    if (config_.velocity_motor) {
      // ODE's motor is a constraint (solved implicitly, like a contact): no
      // step-to-step chatter of a light link under a large explicit torque.
      dJointSetHingeParam(moving.hinge, dParamVel, sign * w.closing_speed[joint_index]);
      dJointSetHingeParam(moving.hinge, dParamFMax, w.closing_torque_nm[joint_index]);
    }
    w.driven.push_back(
        {moving.hinge, sign, w.closing_torque_nm[joint_index], w.closing_speed[joint_index]});
  }

  // Hand links touching the object at the start, and their fingers.
  std::fill(w.touching.begin(), w.touching.end(), 0);
  std::fill(w.finger_touching.begin(), w.finger_touching.end(), 0);
  w.max_depth_m = 0.0;
  w.collide_measuring();
  result.initial_penetration_m = w.max_depth_m;
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    if (w.touching[link] == 0) {
      continue;
    }
    ++result.initial_contact_links;
    const int finger = w.finger_of_link[link];
    if (finger >= 0 && w.finger_touching[static_cast<std::size_t>(finger)] == 0) {
      w.finger_touching[static_cast<std::size_t>(finger)] = 1;
      ++result.initial_contact_fingers;
    }
  }

  const auto settle_steps =
      static_cast<int>(std::lround(std::max(0.0, config_.settle_s) / config_.time_step_s));
  const auto steps =
      static_cast<int>(std::lround(config_.duration_per_direction_s / config_.time_step_s));
  // At least one step: a window under half a step must not call every
  // direction held after its first step.
  const auto rest_steps_needed =
      std::max(1, static_cast<int>(std::lround(config_.rest_window_s / config_.time_step_s)));
  const bool decided_before =
      config_.stop_when_decided && result.initial_penetration_m > config_.max_initial_penetration_m;
  const bool servo =
      config_.velocity_motor && !self_locking_ && config_.backdrivable_squeeze_rad.has_value();
  auto step_world = [&] {
    for (const World::DrivenHinge& drive : w.driven) {
      if (!config_.velocity_motor) {
        dJointAddHingeTorque(drive.hinge, drive.sign * drive.torque_nm);
      }
      if (servo) {
        // Hinge angles count from the closed posture (see lift_test.hpp).
        const double to_go =
            drive.sign * *config_.backdrivable_squeeze_rad - dJointGetHingeAngle(drive.hinge);
        dJointSetHingeParam(drive.hinge, dParamVel,
                            std::clamp(config_.backdrivable_servo_gain_per_s * to_go,
                                       -drive.closing_speed_rad_s, drive.closing_speed_rad_s));
      }
      if (self_locking_) {
        // Worm drive: the finger may close further but not be pushed back
        // open, so the stop on the opening side follows the joint.
        // (Kept inside the other stop: ODE needs lo <= hi.)
        const double angle = dJointGetHingeAngle(drive.hinge);
        const double lo = dJointGetHingeParam(drive.hinge, dParamLoStop);
        const double hi = dJointGetHingeParam(drive.hinge, dParamHiStop);
        if (drive.sign > 0.0) {
          dJointSetHingeParam(drive.hinge, dParamLoStop, std::clamp(angle, lo, hi));
        } else {
          dJointSetHingeParam(drive.hinge, dParamHiStop, std::clamp(angle, lo, hi));
        }
      }
    }
    w.step(config_.time_step_s);
    result.simulated_s += config_.time_step_s;
  };
  // The object's motion from a reference pose (position of its centre of
  // mass, orientation).
  auto motion_from = [&](const Vector3& p_reference, const Eigen::Quaterniond& q_reference) {
    const dReal* position = dBodyGetPosition(w.object_body);
    const dReal* quaternion = dBodyGetQuaternion(w.object_body);
    const Vector3 p_now(position[0], position[1], position[2]);
    const Eigen::Quaterniond q_now(quaternion[0], quaternion[1], quaternion[2], quaternion[3]);
    return std::pair((p_now - p_reference).norm(), q_now.angularDistance(q_reference));
  };

  // Squeeze: no gravity, the fingers close onto the object under their
  // torque; its motion counts from the planned pose. The squeeze is the same
  // in every direction (same start, no gravity), so it is simulated once and
  // its end state (bodies, ratchet stops, generator) restored before each
  // direction.
  dWorldSetGravity(w.world, 0.0, 0.0, 0.0);
  w.random_seed = 0;
  double squeeze_displacement_m = 0.0;
  double squeeze_rotation_rad = 0.0;
  for (int step = 0; step < settle_steps && !decided_before; ++step) {
    step_world();
    const auto [moved_m, turned_rad] = motion_from(w.center_Object, Eigen::Quaterniond::Identity());
    squeeze_displacement_m = std::max(squeeze_displacement_m, moved_m);
    squeeze_rotation_rad = std::max(squeeze_rotation_rad, turned_rad);
  }
  w.squeezed_bodies.clear();
  for (const dBodyID body : w.bodies) {
    World::BodyState state;
    std::copy_n(dBodyGetPosition(body), 3, state.position.begin());
    std::copy_n(dBodyGetQuaternion(body), 4, state.quaternion.begin());
    std::copy_n(dBodyGetLinearVel(body), 3, state.linear_velocity.begin());
    std::copy_n(dBodyGetAngularVel(body), 3, state.angular_velocity.begin());
    w.squeezed_bodies.push_back(state);
  }
  w.squeezed_stops.clear();
  for (const World::DrivenHinge& drive : w.driven) {
    w.squeezed_stops.emplace_back(dJointGetHingeParam(drive.hinge, dParamLoStop),
                                  dJointGetHingeParam(drive.hinge, dParamHiStop));
  }
  const unsigned long squeezed_seed = w.random_seed;
  result.settle_displacement_m = squeeze_displacement_m;
  result.settle_rotation_rad = squeeze_rotation_rad;
  const double settle_displacement_m = squeeze_displacement_m;
  const double settle_rotation_rad = squeeze_rotation_rad;
  const bool settle_finite =
      std::isfinite(settle_displacement_m) && std::isfinite(settle_rotation_rad);
  const bool settled = settle_finite && settle_displacement_m < config_.max_displacement_m &&
                       settle_rotation_rad < config_.max_rotation_rad;
  const bool skip_gravity = decided_before || (config_.stop_when_decided && !settled);

  bool all_held = true;
  for (int direction = 0; direction < 6; ++direction) {
    if (direction > 0) {
      // Each direction starts from the squeeze's end, as in a fresh world.
      w.forget_history();
      for (std::size_t b = 0; b < w.bodies.size(); ++b) {
        const World::BodyState& state = w.squeezed_bodies[b];
        dBodySetPosition(w.bodies[b], state.position[0], state.position[1], state.position[2]);
        dBodySetQuaternion(w.bodies[b], state.quaternion.data());
        dBodySetLinearVel(w.bodies[b], state.linear_velocity[0], state.linear_velocity[1],
                          state.linear_velocity[2]);
        dBodySetAngularVel(w.bodies[b], state.angular_velocity[0], state.angular_velocity[1],
                           state.angular_velocity[2]);
      }
      for (std::size_t h = 0; h < w.driven.size(); ++h) {
        // Widen first: ODE needs lo <= hi at every moment.
        dJointSetHingeParam(w.driven[h].hinge, dParamLoStop, -dInfinity);
        dJointSetHingeParam(w.driven[h].hinge, dParamHiStop, w.squeezed_stops[h].second);
        dJointSetHingeParam(w.driven[h].hinge, dParamLoStop, w.squeezed_stops[h].first);
      }
      w.random_seed = squeezed_seed;
    }
    bool finite = settle_finite;
    // Gravity: motion from where the squeeze left the object.
    const Vector3 gravity = config_.gravity_m_per_s2 * unit_direction(direction);
    dWorldSetGravity(w.world, gravity.x(), gravity.y(), gravity.z());
    const dReal* settled_position = dBodyGetPosition(w.object_body);
    const dReal* settled_quaternion = dBodyGetQuaternion(w.object_body);
    const Vector3 p_settled(settled_position[0], settled_position[1], settled_position[2]);
    const Eigen::Quaterniond q_settled(settled_quaternion[0], settled_quaternion[1],
                                       settled_quaternion[2], settled_quaternion[3]);
    double displacement_m = 0.0;  // worst over the direction's gravity phase
    double rotation_rad = 0.0;
    int rest_steps = 0;
    // The object's pose where the current rest window began.
    Vector3 p_rest_anchor = p_settled;
    Eigen::Quaterniond q_rest_anchor = q_settled;
    for (int step = 0; step < steps && !skip_gravity; ++step) {
      step_world();
      const auto [now_displacement_m, now_rotation_rad] = motion_from(p_settled, q_settled);
      finite = std::isfinite(now_displacement_m) && std::isfinite(now_rotation_rad);
      displacement_m = std::max(displacement_m, now_displacement_m);
      rotation_rad = std::max(rotation_rad, now_rotation_rad);
      if (!config_.stop_when_decided) {
        continue;
      }
      if (!finite || displacement_m >= config_.max_displacement_m ||
          rotation_rad >= config_.max_rotation_rad) {
        break;  // this direction, and so the grasp, has failed
      }
      // At rest: the object has stayed within a small distance and angle of
      // one pose for a whole window (its speed alone is no test: the
      // contacts leave it vibrating at mm/s about a fixed pose) while its
      // worst motion is well inside the limits. The verdict concerns the
      // object only, so finger chatter does not keep the run going.
      const auto [drift_m, drift_rad] = motion_from(p_rest_anchor, q_rest_anchor);
      const bool inside_window =
          drift_m < config_.rest_drift_m && drift_rad < config_.rest_drift_rad;
      if (!inside_window) {
        const dReal* position = dBodyGetPosition(w.object_body);
        const dReal* quaternion = dBodyGetQuaternion(w.object_body);
        p_rest_anchor = Vector3(position[0], position[1], position[2]);
        q_rest_anchor =
            Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3]);
      }
      const bool resting =
          inside_window &&
          displacement_m < config_.rest_limit_fraction * config_.max_displacement_m &&
          rotation_rad < config_.rest_limit_fraction * config_.max_rotation_rad;
      rest_steps = resting ? rest_steps + 1 : 0;
      if (rest_steps >= rest_steps_needed) {
        break;
      }
    }
    displacement_m = std::max(displacement_m, settle_displacement_m);
    rotation_rad = std::max(rotation_rad, settle_rotation_rad);
    const bool held = !decided_before && finite && displacement_m < config_.max_displacement_m &&
                      rotation_rad < config_.max_rotation_rad;
    result.held_per_direction[static_cast<std::size_t>(direction)] = held;
    result.displacement_per_direction_m[static_cast<std::size_t>(direction)] = displacement_m;
    result.rotation_per_direction_rad[static_cast<std::size_t>(direction)] = rotation_rad;
    result.max_displacement_m =
        finite ? std::max(result.max_displacement_m, displacement_m) : INFINITY;
    result.max_rotation_rad = finite ? std::max(result.max_rotation_rad, rotation_rad) : INFINITY;
    all_held = all_held && held;
    ++result.directions_run;
    if (config_.stop_when_decided && !held) {
      break;  // one failed direction fails the grasp
    }
  }
  dJointGroupEmpty(w.contact_group);
  result.held = all_held && result.initial_penetration_m <= config_.max_initial_penetration_m;
  return result;
}

}  // namespace planner::closing
