// Strict reader of the contact-set JSON: every problem names its field.
#include "planner/quality/contacts_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "planner/quality/friction_table.hpp"

namespace planner::quality {

namespace {

using nlohmann::json;

// Thrown inside this file only, turned into ContactsParse::error.
struct FieldError {
  std::string field;
  std::string problem;
};

void check_keys(const json& object, const std::string& where, const std::set<std::string>& known) {
  for (const auto& item : object.items()) {
    if (known.count(item.key()) == 0) {
      throw FieldError{where.empty() ? item.key() : where + "." + item.key(), "unknown field"};
    }
  }
}

double read_number(const json& object, const std::string& key, const std::string& field) {
  const auto it = object.find(key);
  if (it == object.end()) {
    throw FieldError{field, "missing"};
  }
  if (!it->is_number()) {
    throw FieldError{field, "must be a number"};
  }
  const double value = it->get<double>();
  if (!std::isfinite(value)) {
    throw FieldError{field, "must be finite"};
  }
  return value;
}

Vector3 read_vector(const json& object, const std::string& key, const std::string& field) {
  const auto it = object.find(key);
  if (it == object.end()) {
    throw FieldError{field, "missing"};
  }
  if (!it->is_array() || it->size() != 3) {
    throw FieldError{field, "must be an array of 3 numbers"};
  }
  Vector3 value;
  for (int i = 0; i < 3; ++i) {
    const json& element = (*it)[static_cast<std::size_t>(i)];
    if (!element.is_number() || !std::isfinite(element.get<double>())) {
      throw FieldError{field, "must be an array of 3 finite numbers"};
    }
    value[i] = element.get<double>();
  }
  return value;
}

Contact read_contact(const json& item, const std::string& where) {
  if (!item.is_object()) {
    throw FieldError{where, "must be an object"};
  }
  check_keys(item, where,
             {"position", "normal", "friction", "materials", "type", "tangent", "torsion_radius_m",
              "soft_model", "torsional_friction_m"});
  Contact contact;
  contact.position_m = read_vector(item, "position", where + ".position");
  contact.normal = read_vector(item, "normal", where + ".normal");
  const double norm = contact.normal.norm();
  if (std::abs(norm - 1.0) > 1e-6) {
    throw FieldError{where + ".normal",
                     "must be a unit vector (norm " + std::to_string(norm) + ")"};
  }
  std::string type = "point";
  if (const auto it = item.find("type"); it != item.end()) {
    if (!it->is_string()) {
      throw FieldError{where + ".type", "must be a string"};
    }
    type = it->get<std::string>();
  }
  if (type == "frictionless") {
    contact.type = ContactType::frictionless;
    return contact;
  }
  if (type == "point") {
    contact.type = ContactType::point;
  } else if (type == "soft") {
    std::string model = "ellipsoid";
    if (const auto it = item.find("soft_model"); it != item.end()) {
      if (!it->is_string()) {
        throw FieldError{where + ".soft_model", "must be a string"};
      }
      model = it->get<std::string>();
    }
    if (model == "ellipsoid") {
      contact.type = ContactType::soft_ellipsoid;
      contact.torsion_radius_m = read_number(item, "torsion_radius_m", where + ".torsion_radius_m");
      if (contact.torsion_radius_m < 0.0) {
        throw FieldError{where + ".torsion_radius_m", "must be >= 0"};
      }
    } else if (model == "torsional") {
      contact.type = ContactType::soft_torsional;
      contact.torsional_friction_m =
          read_number(item, "torsional_friction_m", where + ".torsional_friction_m");
      if (contact.torsional_friction_m < 0.0) {
        throw FieldError{where + ".torsional_friction_m", "must be >= 0"};
      }
    } else {
      throw FieldError{where + ".soft_model", "must be \"ellipsoid\" or \"torsional\""};
    }
  } else {
    throw FieldError{where + ".type", "must be \"frictionless\", \"point\" or \"soft\""};
  }
  const bool has_friction = item.contains("friction");
  const bool has_materials = item.contains("materials");
  if (has_friction == has_materials) {
    throw FieldError{where + ".friction", has_friction ? "give friction or materials, not both"
                                                       : "missing (or give materials)"};
  }
  if (has_friction) {
    contact.friction = read_number(item, "friction", where + ".friction");
    if (contact.friction < 0.0) {
      throw FieldError{where + ".friction", "must be >= 0"};
    }
  } else {
    const json& materials = item["materials"];
    if (!materials.is_array() || materials.size() != 2 || !materials[0].is_string() ||
        !materials[1].is_string()) {
      throw FieldError{where + ".materials", "must be an array of 2 material names"};
    }
    const auto a = parse_material(materials[0].get<std::string>());
    const auto b = parse_material(materials[1].get<std::string>());
    if (!a || !b) {
      throw FieldError{where + ".materials",
                       "unknown material (glass, metal, plastic, wood, rubber, stone)"};
    }
    const std::optional<double> mu = friction_coefficient(*a, *b);
    if (!mu) {
      throw FieldError{where + ".materials", "no friction value for this pair; give friction"};
    }
    contact.friction = *mu;
  }
  if (item.contains("tangent")) {
    const Vector3 tangent = read_vector(item, "tangent", where + ".tangent");
    if (std::abs(tangent.norm() - 1.0) > 1e-6 || std::abs(tangent.dot(contact.normal)) > 1e-6) {
      throw FieldError{where + ".tangent", "must be a unit vector orthogonal to normal"};
    }
    contact.tangent = tangent;
  }
  return contact;
}

GraspDescription read_grasp(const json& root) {
  if (!root.is_object()) {
    throw FieldError{"(top level)", "must be an object"};
  }
  check_keys(root, "", {"center", "torque_scale_m", "friction_edges", "contacts"});
  GraspDescription grasp;
  grasp.frame.center_m = read_vector(root, "center", "center");
  grasp.frame.torque_scale_m = read_number(root, "torque_scale_m", "torque_scale_m");
  if (!(grasp.frame.torque_scale_m > 0.0)) {
    throw FieldError{"torque_scale_m", "must be > 0"};
  }
  if (const auto it = root.find("friction_edges"); it != root.end()) {
    if (!it->is_number_integer() || it->get<long long>() < 3 || it->get<long long>() > 64) {
      throw FieldError{"friction_edges", "must be an integer from 3 to 64"};
    }
    grasp.friction_edges = it->get<int>();
  }
  const auto contacts = root.find("contacts");
  if (contacts == root.end()) {
    throw FieldError{"contacts", "missing"};
  }
  if (!contacts->is_array()) {
    throw FieldError{"contacts", "must be an array"};
  }
  for (std::size_t i = 0; i < contacts->size(); ++i) {
    grasp.contacts.push_back(read_contact((*contacts)[i], "contacts[" + std::to_string(i) + "]"));
  }
  return grasp;
}

}  // namespace

ContactsParse parse_contacts_json(std::string_view text, std::string_view source) {
  ContactsParse parse;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& error) {
    // parse_error, and also out_of_range for a number past double's range
    // ("1e999"), which escaped as an uncaught exception before
    // (contacts_json_fuzz found it).
    parse.error = std::string(source) + ": not valid JSON: " + error.what();
    return parse;
  }
  try {
    parse.grasp = read_grasp(root);
  } catch (const FieldError& error) {
    parse.error = std::string(source) + ": " + error.field + ": " + error.problem;
  } catch (const json::exception& error) {
    // Every value is type-checked before it is read; this is the net under
    // those checks, so a missed one is an error message, not a crash.
    parse.error = std::string(source) + ": unreadable value: " + error.what();
  }
  return parse;
}

}  // namespace planner::quality
