// A hand: links, joints, actuated DOFs and their coupling to joints,
// eigengrasps, virtual contacts, palm and approach frame. Built once at load
// time (hand_loader.hpp) and immutable afterwards, so one instance can be
// shared by every planner thread. All query functions are allocation-free,
// never throw and are real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/triangle_mesh.hpp"

namespace planner::models {

// Fixed bound so DOF-level FK can keep joint values on the stack.
inline constexpr std::size_t kMaxJoints = 64;

struct CollisionShape {
  enum class Type { box, sphere, cylinder, capsule, mesh };
  Type type = Type::box;
  Vector3 box_size_m = Vector3::Zero();      // box: full edge lengths
  double radius_m = 0.0;                     // sphere, cylinder, capsule
  double length_m = 0.0;                     // cylinder, capsule: along z, without caps
  std::shared_ptr<const TriangleMesh> mesh;  // mesh: in the shape frame, scaled
  // mesh: its convex hull (convex_hull.hpp), what the collision world
  // collides unless asked for the exact trimesh.
  std::shared_ptr<const TriangleMesh> hull;
  Pose X_LinkShape = Pose::Identity();
};

struct Link {
  std::string name;
  int parent_link = -1;                   // -1 for the root (the hand frame)
  int joint = -1;                         // movable joint from the parent, -1 if fixed or root
  Pose X_ParentJoint = Pose::Identity();  // joint origin in the parent link frame
  std::vector<CollisionShape> shapes;
};

struct Joint {
  enum class Type { revolute, prismatic };
  std::string name;
  Type type = Type::revolute;
  int child_link = -1;
  Vector3 axis = Vector3::UnitZ();  // unit, in the joint (= child link) frame
  double lower = 0.0;               // rad or m
  double upper = 0.0;
  // URDF mimic: value = multiplier * value(mimic_of) + offset. Used only for
  // joints no DOF drives.
  int mimic_of = -1;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
  // URDF <limit effort>: the joint's torque (N m) or force (N) limit; 0 when
  // the URDF gives none.
  double effort = 0.0;
};

struct JointCoupling {
  int joint = -1;
  double ratio = 1.0;  // joint = ratio * dof + offset while engaged
  double offset = 0.0;
  // Breakaway DOFs only: a freezing joint (the Barrett proximal link) holds
  // its value after breakaway; the others continue at ratio_after_breakaway.
  bool freezes_on_breakaway = false;
  double ratio_after_breakaway = 1.0;
};

struct Dof {
  enum class Type { rigid, breakaway };
  std::string name;
  Type type = Type::rigid;
  std::vector<JointCoupling> joints;
  double lower = 0.0;
  double upper = 0.0;
  // Signed: positive closes toward upper. 0 = does not move while closing.
  double closing_velocity_per_s = 0.0;
};

struct Eigengrasp {
  std::vector<double> direction;  // one entry per DOF, unit length
  double eigenvalue = 0.0;
  double min_amplitude = 0.0;
  double max_amplitude = 0.0;
};

struct EigengraspSet {
  std::vector<double> origin;  // DOF values, inside the DOF limits
  std::vector<Eigengrasp> eigengrasps;
};

struct VirtualContact {
  int link = -1;
  int finger = -1;                       // -1 = palm
  Vector3 position_m = Vector3::Zero();  // link frame
  Vector3 normal = Vector3::UnitZ();     // outward, unit, link frame
  double friction = 0.5;
  bool soft = false;
};

// A point in some frame with its unit normal (virtual contacts after FK).
struct SurfacePoint {
  Vector3 position_m = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
};

struct Fingertip {
  int link = -1;
  Vector3 point_m = Vector3::Zero();  // link frame
};

// How the finger joints are driven, for the lift test (DESIGN.md section 7:
// "the hand's own drive model and torque limits"). YAML key finger_drive.
struct FingerDrive {
  enum class Type {
    // Worm or lead-screw drive (the Barrett): a finger closes further under
    // its torque, but no load on the object can push it back open.
    self_locking,
    // Tendons, belts, spur gears: a load above the closing torque pushes the
    // finger back open.
    backdrivable,
  };
  Type type = Type::backdrivable;
  // One closing-torque limit (N m) for every driven finger joint; unset: each
  // joint's URDF effort limit (Joint::effort).
  std::optional<double> joint_torque_nm;
};

// Everything a hand file says; filled by the loader, checked by HandModel.
struct HandDescription {
  std::string name;
  std::string source;       // file it came from, for messages
  std::vector<Link> links;  // parents before children; links[0] is the hand frame
  std::vector<Joint> joints;
  std::vector<Dof> dofs;
  EigengraspSet eigengrasps;
  std::vector<VirtualContact> virtual_contacts;
  std::vector<Fingertip> fingertips;
  int palm_link = 0;
  // Approach frame in the hand frame: the hand approaches along its +z
  // (Barrett: out of the palm).
  Pose X_HandApproach = Pose::Identity();
  std::string palm_material = "plastic";
  std::string fingertip_material = "rubber";
  // Link pairs that can touch each other (hand self-collision checks).
  std::vector<std::pair<int, int>> self_collision_pairs;
  FingerDrive finger_drive;
};

class HandModel {
 public:
  // Throws std::runtime_error naming description.source on inconsistent data
  // (sizes, indices, mimic cycles, undriven joints, limits, eigengrasps, a
  // closing joint without a positive finite closing torque).
  explicit HandModel(HandDescription description);

  const std::string& name() const noexcept { return d_.name; }
  const HandDescription& description() const noexcept { return d_; }
  std::size_t dof_count() const noexcept { return d_.dofs.size(); }
  std::size_t joint_count() const noexcept { return d_.joints.size(); }
  std::size_t link_count() const noexcept { return d_.links.size(); }
  std::size_t eigengrasp_count() const noexcept { return d_.eigengrasps.eigengrasps.size(); }
  const std::vector<Link>& links() const noexcept { return d_.links; }
  const std::vector<Joint>& joints() const noexcept { return d_.joints; }
  const std::vector<Dof>& dofs() const noexcept { return d_.dofs; }
  const EigengraspSet& eigengrasps() const noexcept { return d_.eigengrasps; }
  const std::vector<VirtualContact>& virtual_contacts() const noexcept {
    return d_.virtual_contacts;
  }
  const std::vector<Fingertip>& fingertips() const noexcept { return d_.fingertips; }
  const std::vector<std::pair<int, int>>& self_collision_pairs() const noexcept {
    return d_.self_collision_pairs;
  }
  int palm_link() const noexcept { return d_.palm_link; }
  const FingerDrive& finger_drive() const noexcept { return d_.finger_drive; }
  // The torque (N m) with which the drive closes joint j: finger_drive's
  // joint_torque_nm, else the joint's URDF effort limit.
  double joint_closing_torque_nm(std::size_t joint) const noexcept {
    return d_.finger_drive.joint_torque_nm ? *d_.finger_drive.joint_torque_nm
                                           : d_.joints[joint].effort;
  }
  const Pose& X_HandApproach() const noexcept { return d_.X_HandApproach; }

  // -1 when absent. Not for inner loops (string compares).
  int link_index(std::string_view link_name) const noexcept;
  int joint_index(std::string_view joint_name) const noexcept;
  int dof_index(std::string_view dof_name) const noexcept;

  // DOF values -> joint values through the couplings, then URDF mimics.
  // breakaway_at: per DOF, the DOF value at which it broke away (the proximal
  // link stopped), NaN while engaged; an empty span means all engaged.
  // Returns false (and writes nothing) on wrong span sizes.
  bool dofs_to_joints(std::span<const double> dof_values, std::span<const double> breakaway_at,
                      std::span<double> joint_values) const noexcept;
  bool dofs_to_joints(std::span<const double> dof_values,
                      std::span<double> joint_values) const noexcept {
    return dofs_to_joints(dof_values, {}, joint_values);
  }

  // Clamps each DOF into its limits.
  void clamp_dofs(std::span<double> dof_values) const noexcept;

  // dofs = origin + sum_i a_i e_i, clamped to the DOF limits (amplitudes are
  // not clamped; the caller keeps them in [min, max]_amplitude).
  bool amplitudes_to_dofs(std::span<const double> amplitudes,
                          std::span<double> dof_values) const noexcept;
  // Least-squares amplitudes of a posture: a = (E E^T)^-1 E (dofs - origin).
  bool dofs_to_amplitudes(std::span<const double> dof_values,
                          std::span<double> amplitudes) const noexcept;

  // Link poses in the frame of X_ObjectHand (usually the object frame):
  // X_ObjectLink[i] for every link. Allocation-free.
  bool forward_kinematics_joints(std::span<const double> joint_values, const Pose& X_ObjectHand,
                                 std::span<Pose> X_ObjectLink) const noexcept;
  bool forward_kinematics(std::span<const double> dof_values, const Pose& X_ObjectHand,
                          std::span<Pose> X_ObjectLink) const noexcept;
  // forward_kinematics_joints after a change of joint values, for loops that
  // move a few joints at a time: X_ObjectLink must hold the poses of
  // previous_joint_values (same X_ObjectHand), and only links whose joint
  // value differs or whose parent moved are recomputed, by the same products
  // on the same inputs, so the poses equal a full pass bit for bit.
  // moved: scratch, one entry per link. Allocation-free.
  bool update_kinematics_joints(std::span<const double> joint_values,
                                std::span<const double> previous_joint_values,
                                std::span<Pose> X_ObjectLink,
                                std::span<std::uint8_t> moved) const noexcept;

  // Virtual contacts (one per virtual_contacts() entry) in the frame of the
  // link poses given.
  bool virtual_contact_points(std::span<const Pose> X_ObjectLink,
                              std::span<SurfacePoint> out) const noexcept;
  // Fingertip points in the frame of the link poses given.
  bool fingertip_points(std::span<const Pose> X_ObjectLink, std::span<Vector3> out) const noexcept;

 private:
  // X_ObjectLink of one link from its parent's (already in X_ObjectLink).
  Pose child_pose(std::size_t link_index, std::span<const double> joint_values,
                  std::span<const Pose> X_ObjectLink) const noexcept;

  HandDescription d_;
  std::vector<int> mimic_order_;          // undriven mimic joints, parents first
  Eigen::MatrixXd amplitude_projection_;  // (E E^T)^-1 E, k x n
};

}  // namespace planner::models
