// URDF (urdfdom, well-formedness checked first with tinyxml2 for a line
// number) + YAML (the checked reader, planner/yaml) hand loading.
#include "planner/models/hand_loader.hpp"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "planner/models/convex_hull.hpp"
#include "planner/models/mesh_loader.hpp"
#include "planner/models/read_in_child.hpp"
#include "planner/yaml/checked_yaml.hpp"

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
  // urdfdom parses with TinyXML 2.6.2, which read past the end of its
  // buffer on one input of a urdf_fuzz campaign (ASan: heap-buffer-overflow
  // in TiXmlBase::ReadName): so the child reads first.
  read_in_child_first(path, "URDF", "urdfdom", [&xml] { return urdf::parseURDF(xml) != nullptr; });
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
          shape.hull = std::make_shared<const TriangleMesh>(
              convex_hull(loaded, *resolved + " (link '" + link.name + "')"));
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

// ---- YAML (through the checked reader, planner/yaml) ----

using yaml::Value;

constexpr double kAnyFinite = std::numeric_limits<double>::max();

// The index of the link or joint the value names ("unknown link 'x'").
template <typename Named>
int index_by_name(const Value& node, const std::vector<Named>& items, const char* what) {
  const std::string name = node.text();
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) {
      return static_cast<int>(i);
    }
  }
  node.fail(std::string("unknown ") + what + " '" + name + "'");
}

int link_index_of(const Value& node, const HandDescription& d) {
  return index_by_name(node, d.links, "link");
}

int joint_index_of(const Value& node, const HandDescription& d) {
  return index_by_name(node, d.joints, "joint");
}

void read_dofs(const Value& list, HandDescription& d) {
  for (const Value& item : list.items(1, std::numeric_limits<std::size_t>::max(), "DOFs")) {
    item.only_keys({"name", "type", "limits", "closing_velocity", "joints"});
    Dof dof;
    dof.name = item["name"].text();
    dof.type = item["type"].one_of_or("rigid", {"rigid", "breakaway"}) == "rigid"
                   ? Dof::Type::rigid
                   : Dof::Type::breakaway;
    const Value limits_node = item["limits"];
    const std::vector<double> limits = limits_node.numbers(2, -kAnyFinite, kAnyFinite);
    if (!(limits[0] <= limits[1])) {
      limits_node.fail("must be [lower, upper] with lower <= upper");
    }
    dof.lower = limits[0];
    dof.upper = limits[1];
    dof.closing_velocity_per_s = item["closing_velocity"].number_or(0.0, -100.0, 100.0);
    for (const Value& entry :
         item["joints"].items(1, std::numeric_limits<std::size_t>::max(), "joint couplings")) {
      entry.only_keys(
          {"joint", "ratio", "offset", "freezes_on_breakaway", "ratio_after_breakaway"});
      JointCoupling coupling;
      coupling.joint = joint_index_of(entry["joint"], d);
      coupling.ratio = entry["ratio"].number_or(1.0, -kAnyFinite, kAnyFinite);
      coupling.offset = entry["offset"].number_or(0.0, -kAnyFinite, kAnyFinite);
      coupling.freezes_on_breakaway = entry["freezes_on_breakaway"].boolean_or(false);
      coupling.ratio_after_breakaway =
          entry["ratio_after_breakaway"].number_or(coupling.ratio, -kAnyFinite, kAnyFinite);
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

// One value per DOF ("eigengrasp origin has 3 values but the hand has 4 DOFs").
std::vector<double> per_dof_values(const Value& node, const HandDescription& d, const char* what) {
  std::vector<double> values = node.number_list(-kAnyFinite, kAnyFinite);
  if (values.size() != d.dofs.size()) {
    node.fail(std::string(what) + " has " + std::to_string(values.size()) +
              " values but the hand has " + std::to_string(d.dofs.size()) + " DOFs");
  }
  return values;
}

void read_eigengrasps(const Value& node, HandDescription& d) {
  node.only_keys({"origin", "basis"});
  d.eigengrasps.origin = per_dof_values(node["origin"], d, "eigengrasp origin");
  // GraspIt clamps the origin into the DOF limits; so do we.
  for (std::size_t i = 0; i < d.dofs.size(); ++i) {
    d.eigengrasps.origin[i] = std::clamp(d.eigengrasps.origin[i], d.dofs[i].lower, d.dofs[i].upper);
  }
  for (const Value& item :
       node["basis"].items(0, std::numeric_limits<std::size_t>::max(), "eigengrasps")) {
    item.only_keys({"direction", "eigenvalue", "amplitude_limits"});
    Eigengrasp eg;
    const Value direction = item["direction"];
    eg.direction = per_dof_values(direction, d, "eigengrasp");
    double norm = 0.0;
    for (double value : eg.direction) {
      norm += value * value;
    }
    if (norm < 1e-18) {
      direction.fail("eigengrasp direction is zero");
    }
    for (double& value : eg.direction) {
      value /= std::sqrt(norm);  // GraspIt normalises each eigengrasp
    }
    eg.eigenvalue = item["eigenvalue"].number_or(0.0, -kAnyFinite, kAnyFinite);
    if (const Value limits = item["amplitude_limits"]) {
      const std::vector<double> values = limits.numbers(2, -kAnyFinite, kAnyFinite);
      if (!(values[0] <= values[1])) {
        limits.fail("must be [min, max] with min <= max");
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
void read_finger_drive(const Value& node, HandDescription& d) {
  node.only_keys({"type", "joint_torque_nm"});
  d.finger_drive.type = node["type"].one_of({"self_locking", "backdrivable"}) == "self_locking"
                            ? FingerDrive::Type::self_locking
                            : FingerDrive::Type::backdrivable;
  if (const Value torque = node["joint_torque_nm"]) {
    const double value = torque.number(-kAnyFinite, kAnyFinite);
    if (!(value > 0.0)) {
      torque.fail("must be > 0 N m, got " + torque.node().Scalar());
    }
    d.finger_drive.joint_torque_nm = value;
  }
}

void read_virtual_contacts(const Value& list, HandDescription& d) {
  for (const Value& item :
       list.items(0, std::numeric_limits<std::size_t>::max(), "virtual contacts")) {
    item.only_keys({"link", "finger", "position", "normal", "friction", "soft"});
    VirtualContact contact;
    contact.link = link_index_of(item["link"], d);
    contact.finger = static_cast<int>(item["finger"].integer_or(-1, -1, 63));
    contact.position_m = item["position"].vector3(-kAnyFinite, kAnyFinite);
    contact.normal = item["normal"].direction().normalized();
    contact.friction = item["friction"].number_or(0.5, 0.0, 10.0);
    contact.soft = item["soft"].boolean_or(false);
    d.virtual_contacts.push_back(contact);
  }
}

void read_palm(const Value& palm, HandDescription& d) {
  palm.only_keys({"link", "approach", "material"});
  d.palm_link = link_index_of(palm["link"], d);
  if (const Value approach = palm["approach"]) {
    d.X_HandApproach = approach.pose();
  }
  d.palm_material = palm["material"].text_or(d.palm_material);
}

HandDescription description_from_yaml(const std::string& yaml_path, const PackagePath& packages) {
  const Value root = yaml::parse(read_file(yaml_path), yaml_path);
  root.only_keys({"name", "urdf", "dofs", "eigengrasps", "virtual_contacts", "palm",
                  "fingertip_material", "finger_drive", "fingertips", "self_collision_ignore"});
  const std::string base_directory = fs::path(yaml_path).parent_path().string();
  const Value urdf_node = root["urdf"];
  const std::string urdf_uri = urdf_node.text();
  const auto urdf_path = packages.resolve(urdf_uri, base_directory);
  if (!urdf_path) {
    urdf_node.fail("URDF '" + urdf_uri + "' not found in the package path");
  }
  HandDescription d = read_urdf(*urdf_path, packages).description;
  d.source = yaml_path;
  d.name = root["name"].text();
  read_dofs(root["dofs"], d);
  if (const Value eigengrasps = root["eigengrasps"]) {
    read_eigengrasps(eigengrasps, d);
  }
  if (const Value contacts = root["virtual_contacts"]) {
    read_virtual_contacts(contacts, d);
  }
  if (const Value palm = root["palm"]) {
    read_palm(palm, d);
  }
  d.fingertip_material = root["fingertip_material"].text_or(d.fingertip_material);
  if (const Value drive = root["finger_drive"]) {
    read_finger_drive(drive, d);
  }
  if (const Value tips = root["fingertips"]) {
    for (const Value& tip : tips.items()) {
      tip.only_keys({"link", "point"});
      d.fingertips.push_back(
          {link_index_of(tip["link"], d), tip["point"].vector3(-kAnyFinite, kAnyFinite)});
    }
  }
  std::set<std::pair<int, int>> ignore;
  if (const Value pairs = root["self_collision_ignore"]) {
    for (const Value& pair :
         pairs.items(0, std::numeric_limits<std::size_t>::max(), "[link, link] pairs")) {
      const std::vector<Value> links = pair.items(2, 2, "link names");
      const int a = link_index_of(links[0], d);
      const int b = link_index_of(links[1], d);
      ignore.insert({std::min(a, b), std::max(a, b)});
    }
  }
  default_self_collision_pairs(d, ignore);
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
