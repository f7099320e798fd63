// Fuzzes `grasp-tool quality`'s contacts JSON reader (a file from the user):
// any text. Checks that a failed parse says why, naming the source; that a
// successful one gives only what contacts_json.hpp promises (finite
// positions, unit normals, friction >= 0, 3-64 friction edges, a positive
// torque scale, tangents orthogonal to their normals); and that the fast
// exact epsilon of a small parsed grasp is finite, non-negative, and zero
// unless the evaluation succeeded.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"
#include "planner/quality/contacts_json.hpp"
#include "planner/quality/grasp_quality.hpp"

namespace hand_fuzz {
namespace {

bool finite(const planner::Vector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

int contacts_json_one_input(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const planner::quality::ContactsParse parse =
      planner::quality::parse_contacts_json(text, "fuzz.json");
  if (!parse.grasp) {
    check(parse.error.rfind("fuzz.json: ", 0) == 0 && parse.error.size() > 11);
    return 0;
  }
  const planner::quality::GraspDescription& grasp = *parse.grasp;
  check(finite(grasp.frame.center_m));
  check(std::isfinite(grasp.frame.torque_scale_m) && grasp.frame.torque_scale_m > 0.0);
  check(grasp.friction_edges >= 3 && grasp.friction_edges <= 64);
  for (const planner::quality::Contact& contact : grasp.contacts) {
    check(finite(contact.position_m) && finite(contact.normal));
    check(std::abs(contact.normal.norm() - 1.0) <= 1e-6);
    check(std::isfinite(contact.friction) && contact.friction >= 0.0);
    check(contact.torsion_radius_m >= 0.0 && contact.torsional_friction_m >= 0.0);
    if (contact.tangent) {
      check(finite(*contact.tangent) && std::abs(contact.tangent->dot(contact.normal)) <= 1e-6);
    }
  }
  // The evaluation on what parsed: small grasps only (the wrench count, and
  // so the time per input, stays bounded).
  if (grasp.contacts.size() <= 6 && grasp.friction_edges <= 16) {
    const planner::quality::GraspQualityReport report = planner::quality::evaluate_grasp(
        grasp, planner::quality::QualityMethod::fast, planner::quality::GwsNorm::l1);
    check(std::isfinite(report.gws.epsilon) && report.gws.epsilon >= 0.0);
    if (report.gws.status != planner::quality::QualityStatus::ok) {
      check(report.gws.epsilon == 0.0 && !report.force_closure);
    }
  }
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::contacts_json_one_input(data, size);
}
#endif
