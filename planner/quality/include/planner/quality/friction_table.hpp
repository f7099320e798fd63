// Coulomb friction coefficients for material pairs (reference values of the
// GraspIt! world table), so contacts can take mu from what touches what.
#pragma once

#include <optional>
#include <string_view>

namespace planner::quality {

enum class Material { glass, metal, plastic, wood, rubber, stone };

std::optional<Material> parse_material(std::string_view name) noexcept;
std::string_view to_string(Material material) noexcept;

// Symmetric in its arguments. Pairs the reference gives no value for (for
// example stone on glass) return nullopt rather than a made-up number.
std::optional<double> friction_coefficient(Material a, Material b) noexcept;

}  // namespace planner::quality
