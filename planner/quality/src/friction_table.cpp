// The material-pair friction table. Reference values (GraspIt! world table):
// glass/metal 0.2, plastic 0.3, wood 0.4, rubber on glass, metal, plastic or
// wood 1.0, rubber on stone 1.5, rubber on rubber 2.0. Our reading of the
// hard-hard rows: a pair of hard materials takes the larger of the two
// materials' values (glass and metal 0.2, plastic 0.3, wood 0.4), so
// metal-wood is 0.4. Stone is only given against rubber.
#include "planner/quality/friction_table.hpp"

#include <algorithm>

namespace planner::quality {

namespace {

std::optional<double> hard_value(Material material) noexcept {
  switch (material) {
    case Material::glass:
    case Material::metal:
      return 0.2;
    case Material::plastic:
      return 0.3;
    case Material::wood:
      return 0.4;
    case Material::rubber:
    case Material::stone:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Material> parse_material(std::string_view name) noexcept {
  for (const Material material : {Material::glass, Material::metal, Material::plastic,
                                  Material::wood, Material::rubber, Material::stone}) {
    if (to_string(material) == name) {
      return material;
    }
  }
  return std::nullopt;
}

std::string_view to_string(Material material) noexcept {
  switch (material) {
    case Material::glass:
      return "glass";
    case Material::metal:
      return "metal";
    case Material::plastic:
      return "plastic";
    case Material::wood:
      return "wood";
    case Material::rubber:
      return "rubber";
    case Material::stone:
      return "stone";
  }
  return "unknown";
}

std::optional<double> friction_coefficient(Material a, Material b) noexcept {
  if (a == Material::rubber && b == Material::rubber) {
    return 2.0;
  }
  if (b == Material::rubber) {
    std::swap(a, b);
  }
  if (a == Material::rubber) {
    if (b == Material::stone) {
      return 1.5;
    }
    return 1.0;  // glass, metal, plastic, wood
  }
  const std::optional<double> value_a = hard_value(a);
  const std::optional<double> value_b = hard_value(b);
  if (!value_a || !value_b) {
    return std::nullopt;
  }
  return std::max(*value_a, *value_b);
}

}  // namespace planner::quality
