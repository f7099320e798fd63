// Grasp quality from contacts: the fixed-memory evaluator the planner calls
// on its hot paths, and the off-line evaluation grasp-tool uses (either
// method, either GWS norm).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "planner/quality/contact.hpp"
#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/quality_result.hpp"

namespace planner::quality {

// Stage 2: exact 6-D epsilon (+ volume) and closure tests of up to
// max_contacts contacts, all memory allocated here.
class GraspEvaluator {
 public:
  // max_edges_per_contact bounds wrench_count() of any contact passed in
  // (8 for point contacts with 8 edges, 20 for soft_ellipsoid, 16 for
  // soft_torsional with 8 edges). max_facets as in ExpandingPolytope: 0 is
  // the proven bound, e.g. 10 contacts x 8 edges -> 76,000 facets, ~19 MB.
  // linf_max_vertices: vertex capacity of the L-infinity search (its own
  // pool, facets by the proven bound); 0 leaves evaluate_linf() unavailable
  // (it then reports capacity_exceeded).
  GraspEvaluator(std::size_t max_contacts, int friction_edges = kDefaultFrictionEdges,
                 std::size_t max_edges_per_contact = kDefaultFrictionEdges,
                 std::size_t max_facets = 0, std::size_t linf_max_vertices = 0);

  // L1 GWS epsilon (and volume if with_volume; else volume is NaN).
  // Any invalid contact gives invalid_input, epsilon 0.
  // \note real-time safe: no allocation, no exceptions.
  QualityResult evaluate(std::span<const Contact> contacts, const WrenchFrame& frame,
                         bool with_volume) noexcept;

  // L-infinity GWS epsilon (volume not available on this path).
  // \note real-time safe.
  QualityResult evaluate_linf(std::span<const Contact> contacts, const WrenchFrame& frame) noexcept;

  // Form closure: force closure with every contact taken frictionless.
  // \note real-time safe.
  bool form_closure(std::span<const Contact> contacts, const WrenchFrame& frame,
                    double margin = kClosureMargin) noexcept;

  // The wrenches of the last evaluate*/form_closure call.
  std::span<const Wrench> last_wrenches() const noexcept {
    return {wrenches_.data(), wrench_total_};
  }

 private:
  bool build(std::span<const Contact> contacts, const WrenchFrame& frame,
             bool frictionless) noexcept;

  std::size_t max_contacts_;
  int friction_edges_;
  std::vector<Wrench> wrenches_;
  std::vector<std::size_t> counts_;
  std::size_t wrench_total_ = 0;
  ExpandingPolytope<6> polytope_;
  std::optional<ExpandingPolytope<6>> linf_polytope_;
};

enum class QualityMethod { fast, qhull };
enum class GwsNorm { l1, linf };

struct GraspDescription {
  WrenchFrame frame;
  int friction_edges = kDefaultFrictionEdges;
  std::vector<Contact> contacts;
};

struct GraspQualityReport {
  QualityResult gws;  // epsilon and volume of the chosen GWS
  bool force_closure = false;
  bool form_closure = false;
  std::optional<std::string> error;  // set when the GWS could not be built (size bound)
};

// Off-line evaluation (allocates). L-infinity volume always comes from Qhull
// (the fast path does not enumerate the Minkowski sum).
GraspQualityReport evaluate_grasp(const GraspDescription& grasp, QualityMethod method,
                                  GwsNorm norm);

}  // namespace planner::quality
