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

// What a geom is, for the collision callback.
struct GeomTag {
  int link = -1;  // -1: the object
};

struct StepContext {
  dWorldID world = nullptr;
  dJointGroupID contacts = nullptr;
  const GraspContactModel* contact_model = nullptr;
  const LiftTestConfig* config = nullptr;
  double max_depth_m = 0.0;
  bool measure_only = false;
  std::vector<std::uint8_t>* touching = nullptr;  // per link, filled when measuring
  // Link poses at the closed posture, to tell soft contact regions (the
  // fingers move by millimetres while the test runs).
  const std::vector<Pose>* X_ObjectLink = nullptr;
};

void set_rotation(dReal* ode_rotation, const Matrix3& R) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      ode_rotation[r * 4 + c] = R(r, c);
    }
    ode_rotation[r * 4 + 3] = 0.0;
  }
}

void near_callback(void* data, dGeomID a, dGeomID b) {
  auto& context = *static_cast<StepContext*>(data);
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
  dContactGeom geoms[kMaxContactsPerPair];
  int count = 0;
  {
    const std::lock_guard<PriorityInheritanceMutex> lock(models::ode_global_mutex());
    count = dCollide(a, b, kMaxContactsPerPair, geoms, sizeof(dContactGeom));
  }
  for (int i = 0; i < count; ++i) {
    context.max_depth_m = std::max(context.max_depth_m, static_cast<double>(geoms[i].depth));
    if (context.measure_only) {
      (*context.touching)[static_cast<std::size_t>(link)] = 1;
      continue;
    }
    dContact contact{};
    contact.geom = geoms[i];
    const Vector3 p_Object(geoms[i].pos[0], geoms[i].pos[1], geoms[i].pos[2]);
    const auto link_index = static_cast<std::size_t>(link);
    contact.surface =
        lift_contact_surface(*context.contact_model, *context.config, link_index,
                             (*context.X_ObjectLink)[link_index].inverse() * p_Object);
    const dJointID joint = dJointCreateContact(context.world, context.contacts, &contact);
    dJointAttach(joint, dGeomGetBody(a), dGeomGetBody(b));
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

LiftTest::LiftTest(const models::HandModel& hand, const models::ObjectModel& object,
                   const LiftTestConfig& config)
    : hand_(hand),
      object_(object),
      config_(config),
      contact_model_(hand, config.contacts),
      object_mass_kg_(config.object_density_kg_per_m3.value_or(object.density_kg_per_m3) *
                      std::max(object.mass.volume_m3, 1e-9)),
      self_locking_(config.self_locking_fingers.value_or(
          hand.finger_drive().type == models::FingerDrive::Type::self_locking)) {}

LiftTestResult LiftTest::run(const Pose& X_ObjectHand, std::span<const double> closed_dofs,
                             std::span<const double> breakaway_at) const {
  LiftTestResult result;
  std::vector<double> joints(hand_.joint_count());
  std::vector<Pose> X_ObjectLink(hand_.link_count());
  if (!hand_.dofs_to_joints(closed_dofs, breakaway_at, joints) ||
      !hand_.forward_kinematics_joints(joints, X_ObjectHand, X_ObjectLink)) {
    return result;
  }
  result.object_mass_kg = object_mass_kg_;
  result.self_locking = self_locking_;
  // Per joint: closing direction of its torque (0: locked), closing speed
  // and closing torque.
  std::vector<double> torque_sign(hand_.joint_count(), 0.0);
  std::vector<double> closing_speed(hand_.joint_count(), 0.0);
  std::vector<double> closing_torque_nm(hand_.joint_count(), 0.0);
  for (std::size_t j = 0; j < hand_.joint_count(); ++j) {
    closing_torque_nm[j] = config_.joint_torque_nm.value_or(hand_.joint_closing_torque_nm(j));
  }
  for (std::size_t d = 0; d < hand_.dof_count(); ++d) {
    const models::Dof& dof = hand_.dofs()[d];
    const bool broken = dof.type == models::Dof::Type::breakaway && d < breakaway_at.size() &&
                        std::isfinite(breakaway_at[d]);
    for (const models::JointCoupling& coupling : dof.joints) {
      const bool frozen = broken && coupling.freezes_on_breakaway;
      if (!frozen && dof.closing_velocity_per_s != 0.0) {
        const double rate =
            dof.closing_velocity_per_s * (broken ? coupling.ratio_after_breakaway : coupling.ratio);
        torque_sign[static_cast<std::size_t>(coupling.joint)] = rate > 0.0 ? 1.0 : -1.0;
        closing_speed[static_cast<std::size_t>(coupling.joint)] = std::abs(rate);
      }
    }
  }
  // A link is dynamic when its joint or an ancestor's is driven.
  std::vector<std::uint8_t> dynamic(hand_.link_count(), 0);
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    const models::Link& description = hand_.links()[link];
    const bool own =
        description.joint >= 0 && torque_sign[static_cast<std::size_t>(description.joint)] != 0.0;
    const bool parent = description.parent_link >= 0 &&
                        dynamic[static_cast<std::size_t>(description.parent_link)] != 0;
    dynamic[link] = own || parent ? 1 : 0;
  }

  const Vector3 center_Object = object_.mass.center_of_mass_m;
  std::vector<double> vertices;
  vertices.reserve(object_.mesh.vertices_m.size() * 3);
  for (const Vector3& vertex : object_.mesh.vertices_m) {
    for (int i = 0; i < 3; ++i) {
      vertices.push_back(vertex[i] - center_Object[i]);
    }
  }
  std::vector<dTriIndex> indices;
  indices.reserve(object_.mesh.triangles.size() * 3);
  for (const auto& triangle : object_.mesh.triangles) {
    for (const std::uint32_t index : triangle) {
      indices.push_back(static_cast<dTriIndex>(index));
    }
  }
  const double density = object_mass_kg_ / std::max(object_.mass.volume_m3, 1e-9);
  const Matrix3 inertia = object_.mass.inertia_per_density_m5 * density;
  const GeomTag object_tag{-1};
  std::vector<GeomTag> link_tags(hand_.link_count());
  for (std::size_t link = 0; link < hand_.link_count(); ++link) {
    link_tags[link].link = static_cast<int>(link);
  }

  // The squeeze is the same in every direction (same start, no gravity,
  // reseeded generator), so it is simulated once and its end state (bodies,
  // ratchet stops, generator) copied into each later direction's fresh world,
  // at a sixth of the cost. Not the same bits as simulating it again (ODE's
  // space reorders the geoms a body move marks dirty, so contacts come in
  // another order), the same physics: on lift_diagnostic's 64 Barrett grasps
  // every verdict is the same, median CPU 182 -> 129 ms per lift test.
  struct BodyState {
    std::array<dReal, 3> position{};
    std::array<dReal, 4> quaternion{};
    std::array<dReal, 3> linear_velocity{};
    std::array<dReal, 3> angular_velocity{};
  };
  std::vector<BodyState> squeezed_bodies;               // the object, then link bodies in order
  std::vector<std::pair<dReal, dReal>> squeezed_stops;  // per driven hinge: lo, hi
  unsigned long squeezed_seed = 0;
  bool squeezed = false;
  double squeeze_displacement_m = 0.0;
  double squeeze_rotation_rad = 0.0;

  bool all_held = true;
  for (int direction = 0; direction < 6; ++direction) {
    // dWorldQuickStep reorders constraints with ODE's one global random
    // generator, which otherwise carries over from earlier runs: reseed so a
    // direction's result depends only on its input. (Lift tests running on
    // several threads at once would share that generator; the bench and
    // grasp-tool run them on one.)
    dRandSetSeed(0);
    const dWorldID world = dWorldCreate();
    const dSpaceID space = dSimpleSpaceCreate(nullptr);
    const dJointGroupID contact_group = dJointGroupCreate(0);
    const Vector3 gravity = config_.gravity_m_per_s2 * unit_direction(direction);
    dWorldSetGravity(world, 0.0, 0.0, 0.0);  // the squeeze first
    dWorldSetERP(world, config_.joint_erp);
    dWorldSetCFM(world, config_.joint_cfm);
    dWorldSetQuickStepNumIterations(world, config_.solver_iterations);
    dWorldSetContactSurfaceLayer(world, config_.contact_surface_layer_m);

    const dBodyID object_body = dBodyCreate(world);
    dMass object_mass;
    dMassSetParameters(&object_mass, object_mass_kg_, 0, 0, 0, inertia(0, 0), inertia(1, 1),
                       inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2));
    dBodySetMass(object_body, &object_mass);
    dBodySetPosition(object_body, center_Object.x(), center_Object.y(), center_Object.z());
    const dTriMeshDataID mesh_data = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(mesh_data, vertices.data(), 3 * sizeof(double),
                                static_cast<int>(object_.mesh.vertices_m.size()), indices.data(),
                                static_cast<int>(indices.size()), 3 * sizeof(dTriIndex));
    const dGeomID object_geom = dCreateTriMesh(space, mesh_data, nullptr, nullptr, nullptr);
    dGeomSetBody(object_geom, object_body);
    dGeomSetData(object_geom, const_cast<GeomTag*>(&object_tag));

    std::vector<dBodyID> link_bodies(hand_.link_count(), nullptr);
    struct DrivenHinge {
      dJointID hinge;
      double sign;  // closing direction
      double torque_nm;
      double closing_speed_rad_s;
    };
    std::vector<DrivenHinge> driven;
    for (std::size_t link = 0; link < hand_.link_count(); ++link) {
      const models::Link& description = hand_.links()[link];
      const Pose& X_ObjectThis = X_ObjectLink[link];
      // ODE wants the centre of mass at the body origin: the body frame is
      // the link frame moved to the first shape's centre (the hinge anchor is
      // given in world coordinates, so it stays at the joint).
      const Vector3 p_LinkBody =
          description.shapes.empty()
              ? Vector3::Zero()
              : Vector3(description.shapes.front().X_LinkShape.translation());
      if (dynamic[link] != 0) {
        link_bodies[link] = dBodyCreate(world);
        dMass mass;
        const double link_mass_kg =
            std::max(config_.finger_link_mass_kg,
                     description.joint >= 0
                         ? config_.finger_link_mass_per_torque_kg_per_nm *
                               closing_torque_nm[static_cast<std::size_t>(description.joint)]
                         : 0.0);
        if (!description.shapes.empty() &&
            description.shapes.front().type == models::CollisionShape::Type::box) {
          const Vector3& size = description.shapes.front().box_size_m;
          dMassSetBoxTotal(&mass, link_mass_kg, size.x(), size.y(), size.z());
        } else {
          dMassSetSphereTotal(&mass, link_mass_kg, 0.02);
        }
        dBodySetMass(link_bodies[link], &mass);
        const Vector3 p_ObjectBody = X_ObjectThis * p_LinkBody;
        dBodySetPosition(link_bodies[link], p_ObjectBody.x(), p_ObjectBody.y(), p_ObjectBody.z());
        dMatrix3 rotation;
        set_rotation(rotation, X_ObjectThis.linear());
        dBodySetRotation(link_bodies[link], rotation);
        dBodySetGravityMode(link_bodies[link], 0);
        const dJointID hinge = dJointCreateHinge(world, nullptr);
        const dBodyID parent = description.parent_link >= 0
                                   ? link_bodies[static_cast<std::size_t>(description.parent_link)]
                                   : nullptr;
        dJointAttach(hinge, link_bodies[link], parent);
        const auto joint_index = static_cast<std::size_t>(description.joint);
        const models::Joint& joint = hand_.joints()[joint_index];
        const Vector3 axis_Object = X_ObjectThis.linear() * joint.axis;
        dJointSetHingeAnchor(hinge, X_ObjectThis.translation().x(), X_ObjectThis.translation().y(),
                             X_ObjectThis.translation().z());
        dJointSetHingeAxis(hinge, axis_Object.x(), axis_Object.y(), axis_Object.z());
        const double sign = torque_sign[static_cast<std::size_t>(description.joint)];
        const double q = joints[static_cast<std::size_t>(description.joint)];
        if (sign == 0.0) {
          dJointSetHingeParam(hinge, dParamLoStop, 0.0);
          dJointSetHingeParam(hinge, dParamHiStop, 0.0);
        } else {
          // The hinge angle counts from the closed posture.
          dJointSetHingeParam(hinge, dParamLoStop, joint.lower - q);
          dJointSetHingeParam(hinge, dParamHiStop, joint.upper - q);
          if (config_.velocity_motor) {
            // ODE's motor is a constraint (solved implicitly, like a
            // contact): no step-to-step chatter of a light link under a
            // large explicit torque.
            dJointSetHingeParam(hinge, dParamVel,
                                sign * closing_speed[static_cast<std::size_t>(description.joint)]);
            dJointSetHingeParam(hinge, dParamFMax, closing_torque_nm[joint_index]);
          }
          driven.push_back(
              {hinge, sign, closing_torque_nm[joint_index], closing_speed[joint_index]});
        }
      }
      for (const models::CollisionShape& shape : description.shapes) {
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
        dMatrix3 rotation;
        if (link_bodies[link] != nullptr) {
          dGeomSetBody(geom, link_bodies[link]);
          set_rotation(rotation, shape.X_LinkShape.linear());
          dGeomSetOffsetRotation(geom, rotation);
          const Vector3 p_BodyShape = shape.X_LinkShape.translation() - p_LinkBody;
          dGeomSetOffsetPosition(geom, p_BodyShape.x(), p_BodyShape.y(), p_BodyShape.z());
        } else {
          const Pose X_ObjectShape = X_ObjectThis * shape.X_LinkShape;
          set_rotation(rotation, X_ObjectShape.linear());
          dGeomSetRotation(geom, rotation);
          dGeomSetPosition(geom, X_ObjectShape.translation().x(), X_ObjectShape.translation().y(),
                           X_ObjectShape.translation().z());
        }
      }
    }

    StepContext context;
    context.world = world;
    context.contacts = contact_group;
    context.contact_model = &contact_model_;
    context.config = &config_;
    context.X_ObjectLink = &X_ObjectLink;
    if (direction == 0) {
      std::vector<std::uint8_t> touching(hand_.link_count(), 0);
      context.measure_only = true;
      context.touching = &touching;
      dSpaceCollide(space, &context, near_callback);
      result.initial_penetration_m = context.max_depth_m;
      context.measure_only = false;
      std::vector<int> fingers;
      for (std::size_t link = 0; link < hand_.link_count(); ++link) {
        if (touching[link] == 0) {
          continue;
        }
        ++result.initial_contact_links;
        const int finger = finger_of(hand_, static_cast<int>(link));
        if (finger >= 0 && std::find(fingers.begin(), fingers.end(), finger) == fingers.end()) {
          fingers.push_back(finger);
        }
      }
      result.initial_contact_fingers = fingers.size();
    }
    const auto settle_steps =
        static_cast<int>(std::lround(std::max(0.0, config_.settle_s) / config_.time_step_s));
    const auto steps =
        static_cast<int>(std::lround(config_.duration_per_direction_s / config_.time_step_s));
    // At least one step: a window under half a step must not call every
    // direction held after its first step.
    const auto rest_steps_needed =
        std::max(1, static_cast<int>(std::lround(config_.rest_window_s / config_.time_step_s)));
    const bool decided_before = config_.stop_when_decided &&
                                result.initial_penetration_m > config_.max_initial_penetration_m;
    const bool servo =
        config_.velocity_motor && !self_locking_ && config_.backdrivable_squeeze_rad.has_value();
    auto step_world = [&] {
      for (const DrivenHinge& drive : driven) {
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
      dSpaceCollide(space, &context, near_callback);
      dWorldQuickStep(world, config_.time_step_s);
      dJointGroupEmpty(contact_group);
      result.simulated_s += config_.time_step_s;
    };
    // The object's motion from a reference pose (position of its centre of
    // mass, orientation).
    auto motion_from = [&](const Vector3& p_reference, const Eigen::Quaterniond& q_reference) {
      const dReal* position = dBodyGetPosition(object_body);
      const dReal* quaternion = dBodyGetQuaternion(object_body);
      const Vector3 p_now(position[0], position[1], position[2]);
      const Eigen::Quaterniond q_now(quaternion[0], quaternion[1], quaternion[2], quaternion[3]);
      return std::pair((p_now - p_reference).norm(), q_now.angularDistance(q_reference));
    };

    // Squeeze: no gravity, the fingers close onto the object under their
    // torque; its motion counts from the planned pose.
    std::vector<dBodyID> bodies{object_body};
    for (const dBodyID body : link_bodies) {
      if (body != nullptr) {
        bodies.push_back(body);
      }
    }
    if (!squeezed) {
      for (int step = 0; step < settle_steps && !decided_before; ++step) {
        step_world();
        const auto [moved_m, turned_rad] =
            motion_from(center_Object, Eigen::Quaterniond::Identity());
        squeeze_displacement_m = std::max(squeeze_displacement_m, moved_m);
        squeeze_rotation_rad = std::max(squeeze_rotation_rad, turned_rad);
      }
      for (const dBodyID body : bodies) {
        BodyState state;
        std::copy_n(dBodyGetPosition(body), 3, state.position.begin());
        std::copy_n(dBodyGetQuaternion(body), 4, state.quaternion.begin());
        std::copy_n(dBodyGetLinearVel(body), 3, state.linear_velocity.begin());
        std::copy_n(dBodyGetAngularVel(body), 3, state.angular_velocity.begin());
        squeezed_bodies.push_back(state);
      }
      for (const DrivenHinge& drive : driven) {
        squeezed_stops.emplace_back(dJointGetHingeParam(drive.hinge, dParamLoStop),
                                    dJointGetHingeParam(drive.hinge, dParamHiStop));
      }
      squeezed_seed = dRandGetSeed();
      squeezed = true;
      result.settle_displacement_m = squeeze_displacement_m;
      result.settle_rotation_rad = squeeze_rotation_rad;
    } else {
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const BodyState& state = squeezed_bodies[b];
        dBodySetPosition(bodies[b], state.position[0], state.position[1], state.position[2]);
        dBodySetQuaternion(bodies[b], state.quaternion.data());
        dBodySetLinearVel(bodies[b], state.linear_velocity[0], state.linear_velocity[1],
                          state.linear_velocity[2]);
        dBodySetAngularVel(bodies[b], state.angular_velocity[0], state.angular_velocity[1],
                           state.angular_velocity[2]);
      }
      for (std::size_t h = 0; h < driven.size(); ++h) {
        // Widen first: ODE needs lo <= hi at every moment.
        dJointSetHingeParam(driven[h].hinge, dParamLoStop, -dInfinity);
        dJointSetHingeParam(driven[h].hinge, dParamHiStop, squeezed_stops[h].second);
        dJointSetHingeParam(driven[h].hinge, dParamLoStop, squeezed_stops[h].first);
      }
      dRandSetSeed(squeezed_seed);
    }
    const double settle_displacement_m = squeeze_displacement_m;
    const double settle_rotation_rad = squeeze_rotation_rad;
    bool finite = std::isfinite(settle_displacement_m) && std::isfinite(settle_rotation_rad);
    const bool settled = finite && settle_displacement_m < config_.max_displacement_m &&
                         settle_rotation_rad < config_.max_rotation_rad;
    const bool skip_gravity = decided_before || (config_.stop_when_decided && !settled);

    // Gravity: motion from where the squeeze left the object.
    dWorldSetGravity(world, gravity.x(), gravity.y(), gravity.z());
    const dReal* settled_position = dBodyGetPosition(object_body);
    const dReal* settled_quaternion = dBodyGetQuaternion(object_body);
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
        const dReal* position = dBodyGetPosition(object_body);
        const dReal* quaternion = dBodyGetQuaternion(object_body);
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
    const bool decided = config_.stop_when_decided && !held;

    dJointGroupDestroy(contact_group);
    dSpaceDestroy(space);  // destroys its geoms
    dGeomTriMeshDataDestroy(mesh_data);
    dWorldDestroy(world);  // destroys bodies and joints
    if (decided) {
      break;  // one failed direction fails the grasp
    }
  }
  result.held = all_held && result.initial_penetration_m <= config_.max_initial_penetration_m;
  return result;
}

}  // namespace planner::closing
