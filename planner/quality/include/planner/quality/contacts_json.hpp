// Reads the contact-set JSON of `grasp-tool quality` (format in issue 4):
// {"center": [x,y,z], "torque_scale_m": r, "friction_edges": 8,
//  "contacts": [{"position": [...], "normal": [...], "friction": 0.5,
//                "type": "point", "tangent": [...]}]}
// Also accepted per contact: "materials": ["rubber", "wood"] instead of
// "friction" (friction table), "torsion_radius_m" (type "soft", the 20-edge
// ellipsoid model) and "soft_model": "torsional" with "torsional_friction_m".
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "planner/quality/grasp_quality.hpp"

namespace planner::quality {

struct ContactsParse {
  std::optional<GraspDescription> grasp;
  // When grasp is empty: "<source>: <field path>: <problem>".
  std::string error;
};

ContactsParse parse_contacts_json(std::string_view text, std::string_view source);

}  // namespace planner::quality
