// URDF (urdfdom, well-formedness checked first with tinyxml2 for a line
// number) + YAML (yaml-cpp) hand loading.
#include "planner/models/hand_loader.hpp"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "planner/models/mesh_loader.hpp"

namespace planner::models {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw std::runtime_error(path + ": file not found");
  }
  std::ifstream stream(path, std::ios::binary);
  std::stringstream contents;
  contents << stream.rdbuf();
  if (!stream.good() && !stream.eof()) {
    throw std::runtime_error(path + ": cannot read file");
  }
  return contents.str();
}

Pose to_pose(const urdf::Pose& pose) {
  Pose X = Pose::Identity();
  X.translation() = Vector3(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

struct UrdfHand {
  HandDescription description;
  std::string robot_name;
};

void check_finite(const std::string& path, const std::string& what, double value) {
  if (!std::isfinite(value)) {
    throw std::runtime_error(path + ": " + what + " is not a finite number");
  }
}

UrdfHand read_urdf(const std::string& path, const PackagePath& packages) {
  const std::string xml = read_file(path);
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(path + ":" + std::to_string(document.ErrorLineNum()) +
                             ": malformed XML: " + document.ErrorStr());
  }
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model || !model->getRoot()) {
    throw std::runtime_error(path +
                             ": not a valid URDF (urdfdom rejected it; its message is printed "
                             "above: missing <robot>, unknown link or joint, several roots...)");
  }
  const std::string base_directory = fs::path(path).parent_path().string();
  UrdfHand result;
  result.robot_name = model->getName();
  HandDescription& d = result.description;
  d.source = path;
  // Breadth-first from the root, so parents come before children.
  std::vector<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  std::map<std::string, int> link_index;
  std::map<std::string, int> joint_index;
  std::vector<std::pair<int, std::string>> mimic_names;
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const urdf::LinkConstSharedPtr& source = queue[next];
    Link link;
    link.name = source->name;
    if (const auto parent_joint = source->parent_joint) {
      link.parent_link = link_index.at(parent_joint->parent_link_name);
      link.X_ParentJoint = to_pose(parent_joint->parent_to_joint_origin_transform);
      if (!link.X_ParentJoint.matrix().allFinite()) {
        throw std::runtime_error(path + ": joint '" + parent_joint->name +
                                 "' has a non-finite origin");
      }
      const int type = parent_joint->type;
      if (type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
          type == urdf::Joint::PRISMATIC) {
        Joint joint;
        joint.name = parent_joint->name;
        joint.type =
            type == urdf::Joint::PRISMATIC ? Joint::Type::prismatic : Joint::Type::revolute;
        joint.child_link = static_cast<int>(next);
        joint.axis = Vector3(parent_joint->axis.x, parent_joint->axis.y, parent_joint->axis.z);
        if (!joint.axis.allFinite() || joint.axis.norm() < 1e-9) {
          throw std::runtime_error(path + ": joint '" + joint.name + "' has an invalid axis");
        }
        joint.axis.normalize();
        if (type == urdf::Joint::CONTINUOUS || !parent_joint->limits) {
          joint.lower = -M_PI;
          joint.upper = M_PI;
        } else {
          joint.lower = parent_joint->limits->lower;
          joint.upper = parent_joint->limits->upper;
        }
        if (parent_joint->limits) {
          joint.effort = parent_joint->limits->effort;
          check_finite(path, "effort limit of joint '" + joint.name + "'", joint.effort);
          if (joint.effort < 0.0) {
            throw std::runtime_error(path + ": joint '" + joint.name +
                                     "' has a negative effort limit");
          }
        }
        check_finite(path, "limit of joint '" + joint.name + "'", joint.lower);
        check_finite(path, "limit of joint '" + joint.name + "'", joint.upper);
        if (parent_joint->mimic) {
          joint.mimic_multiplier = parent_joint->mimic->multiplier;
          joint.mimic_offset = parent_joint->mimic->offset;
          mimic_names.emplace_back(static_cast<int>(d.joints.size()),
                                   parent_joint->mimic->joint_name);
        }
        link.joint = static_cast<int>(d.joints.size());
        joint_index[joint.name] = link.joint;
        d.joints.push_back(joint);
      } else if (type != urdf::Joint::FIXED) {
        throw std::runtime_error(path + ": joint '" + parent_joint->name +
                                 "' has an unsupported type (only revolute, continuous, "
                                 "prismatic and fixed)");
      }
    }
    for (const auto& collision : source->collision_array) {
      if (!collision || !collision->geometry) {
        continue;
      }
      CollisionShape shape;
      shape.X_LinkShape = to_pose(collision->origin);
      const auto& geometry = *collision->geometry;
      switch (geometry.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(geometry);
          shape.type = CollisionShape::Type::box;
          shape.box_size_m = Vector3(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::SPHERE:
          shape.type = CollisionShape::Type::sphere;
          shape.radius_m = static_cast<const urdf::Sphere&>(geometry).radius;
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
          shape.type = CollisionShape::Type::cylinder;
          shape.radius_m = cylinder.radius;
          shape.length_m = cylinder.length;
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
          const auto resolved = packages.resolve(mesh.filename, base_directory);
          if (!resolved) {
            std::string roots;
            for (const auto& root : packages.roots()) {
              roots += " " + root;
            }
            throw std::runtime_error(path + ": link '" + link.name + "': mesh '" + mesh.filename +
                                     "' not found in the package path:" + roots);
          }
          TriangleMesh loaded = load_mesh(*resolved);
          for (auto& vertex : loaded.vertices_m) {
            vertex = vertex.cwiseProduct(Vector3(mesh.scale.x, mesh.scale.y, mesh.scale.z));
          }
          shape.type = CollisionShape::Type::mesh;
          shape.mesh = std::make_shared<const TriangleMesh>(std::move(loaded));
          break;
        }
        default:
          throw std::runtime_error(path + ": link '" + link.name + "': unsupported geometry");
      }
      if (!shape.X_LinkShape.matrix().allFinite() || !shape.box_size_m.allFinite() ||
          !std::isfinite(shape.radius_m) || !std::isfinite(shape.length_m)) {
        throw std::runtime_error(path + ": link '" + link.name +
                                 "': collision geometry has a non-finite number");
      }
      link.shapes.push_back(std::move(shape));
    }
    link_index[link.name] = static_cast<int>(d.links.size());
    d.links.push_back(std::move(link));
    for (const auto& child : source->child_links) {
      queue.push_back(child);
    }
  }
  for (const auto& [joint, target] : mimic_names) {
    const auto found = joint_index.find(target);
    if (found == joint_index.end()) {
      throw std::runtime_error(path + ": joint '" + d.joints[static_cast<std::size_t>(joint)].name +
                               "' mimics unknown joint '" + target + "'");
    }
    d.joints[static_cast<std::size_t>(joint)].mimic_of = found->second;
  }
  return result;
}

// Self-collision candidates: every link pair with geometry except parent and
// child (they touch at the joint by design) and siblings on the same parent
// (finger bases on the palm, which cannot reach each other).
void default_self_collision_pairs(HandDescription& d, const std::set<std::pair<int, int>>& ignore) {
  for (std::size_t a = 0; a < d.links.size(); ++a) {
    for (std::size_t b = a + 1; b < d.links.size(); ++b) {
      const Link& first = d.links[a];
      const Link& second = d.links[b];
      if (first.shapes.empty() || second.shapes.empty()) {
        continue;
      }
      const int ia = static_cast<int>(a);
      const int ib = static_cast<int>(b);
      if (second.parent_link == ia || first.parent_link == ib ||
          first.parent_link == second.parent_link || ignore.contains({ia, ib})) {
        continue;
      }
      d.self_collision_pairs.emplace_back(ia, ib);
    }
  }
}

// ---- YAML ----

struct YamlContext {
  std::string path;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const {
    const YAML::Mark mark = node.Mark();
    std::string where = path;
    if (mark.line >= 0) {
      where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    }
    throw std::runtime_error(where + ": " + problem);
  }

  YAML::Node require(const YAML::Node& node, const char* key) const {
    if (!node.IsMap()) {
      fail(node, std::string("expected a map with key '") + key + "'");
    }
    const YAML::Node value = node[key];
    if (!value) {
      fail(node, std::string("missing key '") + key + "'");
    }
    return value;
  }

  double number(const YAML::Node& node, const std::string& what) const {
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, what + ": expected a number");
    }
    if (!std::isfinite(value)) {
      fail(node, what + ": not a finite number");
    }
    return value;
  }

  double number_or(const YAML::Node& map, const char* key, double fallback) const {
    const YAML::Node value = map[key];
    return value ? number(value, key) : fallback;
  }

  std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) {
      fail(node, what + ": expected a string");
    }
    return node.as<std::string>();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence()) {
      fail(node, what + ": expected a list of numbers");
    }
    std::vector<double> values;
    for (const auto& item : node) {
      values.push_back(number(item, what));
    }
    return values;
  }

  Vector3 vector3(const YAML::Node& node, const std::string& what) const {
    const auto values = numbers(node, what);
    if (values.size() != 3) {
      fail(node, what + ": expected 3 numbers, got " + std::to_string(values.size()));
    }
    return Vector3(values[0], values[1], values[2]);
  }

  // {xyz: [..], rpy: [..]} (URDF convention: fixed-axis roll, pitch, yaw).
  Pose pose(const YAML::Node& node, const std::string& what) const {
    Pose X = Pose::Identity();
    if (const auto xyz = node["xyz"]) {
      X.translation() = vector3(xyz, what + ".xyz");
    }
    if (const auto rpy = node["rpy"]) {
      const Vector3 angles = vector3(rpy, what + ".rpy");
      X.linear() = (Eigen::AngleAxisd(angles.z(), Vector3::UnitZ()) *
                    Eigen::AngleAxisd(angles.y(), Vector3::UnitY()) *
                    Eigen::AngleAxisd(angles.x(), Vector3::UnitX()))
                       .toRotationMatrix();
    }
    return X;
  }

  int link(const YAML::Node& node, const HandDescription& d) const {
    const std::string name = text(node, "link");
    for (std::size_t i = 0; i < d.links.size(); ++i) {
      if (d.links[i].name == name) {
        return static_cast<int>(i);
      }
    }
    fail(node, "unknown link '" + name + "'");
  }

  int joint(const YAML::Node& node, const HandDescription& d) const {
    const std::string name = text(node, "joint");
    for (std::size_t i = 0; i < d.joints.size(); ++i) {
      if (d.joints[i].name == name) {
        return static_cast<int>(i);
      }
    }
    fail(node, "unknown joint '" + name + "'");
  }
};

void read_dofs(const YamlContext& yaml, const YAML::Node& list, HandDescription& d) {
  if (!list.IsSequence() || list.size() == 0) {
    yaml.fail(list, "dofs: expected a non-empty list");
  }
  for (const auto& item : list) {
    Dof dof;
    dof.name = yaml.text(yaml.require(item, "name"), "dof name");
    const std::string type = item["type"] ? yaml.text(item["type"], "dof type") : "rigid";
    if (type == "rigid") {
      dof.type = Dof::Type::rigid;
    } else if (type == "breakaway") {
      dof.type = Dof::Type::breakaway;
    } else {
      yaml.fail(item["type"], "dof type must be 'rigid' or 'breakaway', not '" + type + "'");
    }
    const auto limits = yaml.numbers(yaml.require(item, "limits"), "dof limits");
    if (limits.size() != 2 || !(limits[0] <= limits[1])) {
      yaml.fail(item["limits"], "dof limits: expected [lower, upper] with lower <= upper");
    }
    dof.lower = limits[0];
    dof.upper = limits[1];
    dof.closing_velocity_per_s = yaml.number_or(item, "closing_velocity", 0.0);
    const YAML::Node joints = yaml.require(item, "joints");
    if (!joints.IsSequence() || joints.size() == 0) {
      yaml.fail(joints, "dof '" + dof.name + "': joints: expected a non-empty list");
    }
    for (const auto& entry : joints) {
      JointCoupling coupling;
      coupling.joint = yaml.joint(yaml.require(entry, "joint"), d);
      coupling.ratio = yaml.number_or(entry, "ratio", 1.0);
      coupling.offset = yaml.number_or(entry, "offset", 0.0);
      coupling.freezes_on_breakaway =
          entry["freezes_on_breakaway"] && entry["freezes_on_breakaway"].as<bool>();
      coupling.ratio_after_breakaway =
          yaml.number_or(entry, "ratio_after_breakaway", coupling.ratio);
      dof.joints.push_back(coupling);
    }
    d.dofs.push_back(std::move(dof));
  }
}

// Amplitude range keeping origin + a e inside every DOF's limits.
std::pair<double, double> amplitude_range(const HandDescription& d, const std::vector<double>& e) {
  double low = -1e9;
  double high = 1e9;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (std::abs(e[i]) < 1e-12) {
      continue;
    }
    const double to_lower = (d.dofs[i].lower - d.eigengrasps.origin[i]) / e[i];
    const double to_upper = (d.dofs[i].upper - d.eigengrasps.origin[i]) / e[i];
    low = std::max(low, std::min(to_lower, to_upper));
    high = std::min(high, std::max(to_lower, to_upper));
  }
  return {low, high};
}

void read_eigengrasps(const YamlContext& yaml, const YAML::Node& node, HandDescription& d) {
  const YAML::Node origin = yaml.require(node, "origin");
  d.eigengrasps.origin = yaml.numbers(origin, "eigengrasp origin");
  if (d.eigengrasps.origin.size() != d.dofs.size()) {
    yaml.fail(origin, "eigengrasp origin has " + std::to_string(d.eigengrasps.origin.size()) +
                          " values but the hand has " + std::to_string(d.dofs.size()) + " DOFs");
  }
  // GraspIt clamps the origin into the DOF limits; so do we.
  for (std::size_t i = 0; i < d.dofs.size(); ++i) {
    d.eigengrasps.origin[i] = std::clamp(d.eigengrasps.origin[i], d.dofs[i].lower, d.dofs[i].upper);
  }
  const YAML::Node basis = yaml.require(node, "basis");
  if (!basis.IsSequence()) {
    yaml.fail(basis, "eigengrasp basis: expected a list");
  }
  for (const auto& item : basis) {
    Eigengrasp eg;
    const YAML::Node direction = yaml.require(item, "direction");
    eg.direction = yaml.numbers(direction, "eigengrasp direction");
    if (eg.direction.size() != d.dofs.size()) {
      yaml.fail(direction, "eigengrasp has " + std::to_string(eg.direction.size()) +
                               " values but the hand has " + std::to_string(d.dofs.size()) +
                               " DOFs");
    }
    double norm = 0.0;
    for (double value : eg.direction) {
      norm += value * value;
    }
    if (norm < 1e-18) {
      yaml.fail(direction, "eigengrasp direction is zero");
    }
    for (double& value : eg.direction) {
      value /= std::sqrt(norm);  // GraspIt normalises each eigengrasp
    }
    eg.eigenvalue = yaml.number_or(item, "eigenvalue", 0.0);
    if (const auto limits = item["amplitude_limits"]) {
      const auto values = yaml.numbers(limits, "amplitude_limits");
      if (values.size() != 2 || !(values[0] <= values[1])) {
        yaml.fail(limits, "amplitude_limits: expected [min, max] with min <= max");
      }
      eg.min_amplitude = values[0];
      eg.max_amplitude = values[1];
    } else {
      std::tie(eg.min_amplitude, eg.max_amplitude) = amplitude_range(d, eg.direction);
    }
    d.eigengrasps.eigengrasps.push_back(std::move(eg));
  }
}

// finger_drive: {type: self_locking | backdrivable, joint_torque_nm: N m}.
// Without the key: backdrivable, each joint's URDF effort (the conservative
// reading of a hand whose drive nobody described).
void read_finger_drive(const YamlContext& yaml, const YAML::Node& node, HandDescription& d) {
  if (!node.IsMap()) {
    yaml.fail(node, "finger_drive: expected a map with 'type' and optionally 'joint_torque_nm'");
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (key != "type" && key != "joint_torque_nm") {
      yaml.fail(entry.first,
                "finger_drive: unknown key '" + key + "' (known: type, joint_torque_nm)");
    }
  }
  const YAML::Node type_node = yaml.require(node, "type");
  const std::string type = yaml.text(type_node, "finger_drive.type");
  if (type == "self_locking") {
    d.finger_drive.type = FingerDrive::Type::self_locking;
  } else if (type == "backdrivable") {
    d.finger_drive.type = FingerDrive::Type::backdrivable;
  } else {
    yaml.fail(type_node,
              "finger_drive.type must be 'self_locking' or 'backdrivable', not '" + type + "'");
  }
  if (const YAML::Node torque = node["joint_torque_nm"]) {
    const double value = yaml.number(torque, "finger_drive.joint_torque_nm");
    if (!(value > 0.0)) {
      yaml.fail(torque, "finger_drive.joint_torque_nm must be > 0 N m, not " + torque.Scalar());
    }
    d.finger_drive.joint_torque_nm = value;
  }
}

void read_virtual_contacts(const YamlContext& yaml, const YAML::Node& list, HandDescription& d) {
  if (!list.IsSequence()) {
    yaml.fail(list, "virtual_contacts: expected a list");
  }
  for (const auto& item : list) {
    VirtualContact contact;
    contact.link = yaml.link(yaml.require(item, "link"), d);
    contact.finger = static_cast<int>(yaml.number_or(item, "finger", -1.0));
    contact.position_m = yaml.vector3(yaml.require(item, "position"), "virtual contact position");
    const Vector3 normal = yaml.vector3(yaml.require(item, "normal"), "virtual contact normal");
    if (normal.norm() < 1e-9) {
      yaml.fail(item["normal"], "virtual contact normal is zero");
    }
    contact.normal = normal.normalized();
    contact.friction = yaml.number_or(item, "friction", 0.5);
    contact.soft = item["soft"] && item["soft"].as<bool>();
    d.virtual_contacts.push_back(contact);
  }
}

HandDescription description_from_yaml(const std::string& yaml_path, const PackagePath& packages) {
  const std::string text = read_file(yaml_path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(yaml_path + ":" + std::to_string(error.mark.line + 1) + ":" +
                             std::to_string(error.mark.column + 1) +
                             ": malformed YAML: " + error.msg);
  }
  const YamlContext yaml{yaml_path};
  if (!root.IsMap()) {
    yaml.fail(root, "expected a map at the top level");
  }
  const std::string base_directory = fs::path(yaml_path).parent_path().string();
  const YAML::Node urdf_node = yaml.require(root, "urdf");
  const std::string urdf_uri = yaml.text(urdf_node, "urdf");
  const auto urdf_path = packages.resolve(urdf_uri, base_directory);
  if (!urdf_path) {
    yaml.fail(urdf_node, "URDF '" + urdf_uri + "' not found in the package path");
  }
  HandDescription d = read_urdf(*urdf_path, packages).description;
  d.source = yaml_path;
  d.name = yaml.text(yaml.require(root, "name"), "name");
  read_dofs(yaml, yaml.require(root, "dofs"), d);
  try {
    if (const auto eigengrasps = root["eigengrasps"]) {
      read_eigengrasps(yaml, eigengrasps, d);
    }
    if (const auto contacts = root["virtual_contacts"]) {
      read_virtual_contacts(yaml, contacts, d);
    }
    if (const auto palm = root["palm"]) {
      d.palm_link = yaml.link(yaml.require(palm, "link"), d);
      if (const auto approach = palm["approach"]) {
        d.X_HandApproach = yaml.pose(approach, "palm.approach");
      }
      if (const auto material = palm["material"]) {
        d.palm_material = yaml.text(material, "palm.material");
      }
    }
    if (const auto material = root["fingertip_material"]) {
      d.fingertip_material = yaml.text(material, "fingertip_material");
    }
    if (const auto drive = root["finger_drive"]) {
      read_finger_drive(yaml, drive, d);
    }
    if (const auto tips = root["fingertips"]) {
      for (const auto& tip : tips) {
        d.fingertips.push_back({yaml.link(yaml.require(tip, "link"), d),
                                yaml.vector3(yaml.require(tip, "point"), "fingertip point")});
      }
    }
    std::set<std::pair<int, int>> ignore;
    if (const auto pairs = root["self_collision_ignore"]) {
      for (const auto& pair : pairs) {
        if (!pair.IsSequence() || pair.size() != 2) {
          yaml.fail(pair, "self_collision_ignore: expected pairs of link names");
        }
        const int a = yaml.link(pair[0], d);
        const int b = yaml.link(pair[1], d);
        ignore.insert({std::min(a, b), std::max(a, b)});
      }
    }
    default_self_collision_pairs(d, ignore);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(yaml_path + ":" + std::to_string(error.mark.line + 1) + ": " +
                             error.msg);
  }
  return d;
}

}  // namespace

std::vector<std::string> builtin_hand_names() {
  return {"barrett", "human", "dlr", "robonaut"};
}

HandModel load_hand_description(const std::string& yaml_path, const PackagePath& packages) {
  return HandModel(description_from_yaml(yaml_path, packages));
}

HandModel load_hand_urdf(const std::string& urdf_path, const PackagePath& packages) {
  UrdfHand urdf = read_urdf(urdf_path, packages);
  HandDescription& d = urdf.description;
  d.name = urdf.robot_name;
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const Joint& joint = d.joints[j];
    if (joint.mimic_of >= 0) {
      continue;
    }
    Dof dof;
    dof.name = joint.name;
    dof.lower = joint.lower;
    dof.upper = joint.upper;
    dof.joints.push_back({static_cast<int>(j), 1.0, 0.0, false, 1.0});
    d.dofs.push_back(std::move(dof));
  }
  default_self_collision_pairs(d, {});
  return HandModel(std::move(d));
}

HandModel load_hand(const std::string& name_or_path, const PackagePath& packages) {
  for (const auto& name : builtin_hand_names()) {
    if (name_or_path == name) {
      const std::string relative = name + "/" + name + ".yaml";
      std::string roots;
      for (const auto& root : packages.roots()) {
        const fs::path candidate = fs::path(root) / relative;
        if (fs::exists(candidate)) {
          return load_hand_description(candidate.string(), packages);
        }
        roots += " " + root;
      }
      throw std::runtime_error(
          "built-in hand '" + name + "': " +
          (packages.models_problem().empty()
               ? relative + " not found in the package path:" + (roots.empty() ? " (empty)" : roots)
               : packages.models_problem()));
    }
  }
  if (name_or_path.ends_with(".urdf")) {
    return load_hand_urdf(name_or_path, packages);
  }
  if (!name_or_path.ends_with(".yaml") && !name_or_path.ends_with(".yml")) {
    std::string known;
    for (const auto& name : builtin_hand_names()) {
      known += " " + name;
    }
    throw std::runtime_error("unknown hand '" + name_or_path + "' (built-in:" + known +
                             "; or a .yaml hand description or .urdf path)");
  }
  return load_hand_description(name_or_path, packages);
}

}  // namespace planner::models
