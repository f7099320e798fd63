// Grasp-level quality: contacts -> wrenches -> epsilon/volume/closure.
#include "planner/quality/grasp_quality.hpp"

#include <limits>

#include "planner/quality/minkowski.hpp"
#include "planner/quality/qhull_quality.hpp"

namespace planner::quality {

std::string_view to_string(QualityStatus status) noexcept {
  switch (status) {
    case QualityStatus::ok:
      return "ok";
    case QualityStatus::not_full_dimensional:
      return "not_full_dimensional";
    case QualityStatus::invalid_input:
      return "invalid_input";
    case QualityStatus::capacity_exceeded:
      return "capacity_exceeded";
    case QualityStatus::numerical_failure:
      return "numerical_failure";
  }
  return "unknown";
}

GraspEvaluator::GraspEvaluator(std::size_t max_contacts, int friction_edges,
                               std::size_t max_edges_per_contact, std::size_t max_facets,
                               std::size_t linf_max_vertices)
    : max_contacts_(max_contacts),
      friction_edges_(friction_edges),
      wrenches_(max_contacts * max_edges_per_contact),
      counts_(max_contacts),
      polytope_(max_contacts * max_edges_per_contact, max_facets) {
  if (linf_max_vertices > 0) {
    linf_polytope_.emplace(linf_max_vertices);
  }
}

bool GraspEvaluator::build(std::span<const Contact> contacts, const WrenchFrame& frame,
                           bool frictionless) noexcept {
  wrench_total_ = 0;
  if (contacts.size() > max_contacts_) {
    return false;
  }
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    Contact contact = contacts[c];
    if (frictionless) {
      contact.type = ContactType::frictionless;
    }
    const std::size_t written = contact_wrenches(
        contact, frame, friction_edges_, std::span<Wrench>(wrenches_).subspan(wrench_total_));
    if (written == 0) {
      return false;
    }
    counts_[c] = written;
    wrench_total_ += written;
  }
  return true;
}

QualityResult GraspEvaluator::evaluate(std::span<const Contact> contacts, const WrenchFrame& frame,
                                       bool with_volume) noexcept {
  if (!build(contacts, frame, false)) {
    QualityResult result;
    result.status = contacts.size() > max_contacts_ ? QualityStatus::capacity_exceeded
                                                    : QualityStatus::invalid_input;
    return result;
  }
  const std::span<const Wrench> wrenches(wrenches_.data(), wrench_total_);
  return with_volume ? polytope_.epsilon_and_volume(wrenches) : polytope_.epsilon(wrenches);
}

QualityResult GraspEvaluator::evaluate_linf(std::span<const Contact> contacts,
                                            const WrenchFrame& frame) noexcept {
  if (!build(contacts, frame, false)) {
    QualityResult result;
    result.status = contacts.size() > max_contacts_ ? QualityStatus::capacity_exceeded
                                                    : QualityStatus::invalid_input;
    return result;
  }
  if (!linf_polytope_) {
    QualityResult result;
    result.status = QualityStatus::capacity_exceeded;
    return result;
  }
  return linf_polytope_->epsilon_minkowski(
      std::span<const Wrench>(wrenches_.data(), wrench_total_),
      std::span<const std::size_t>(counts_.data(), contacts.size()));
}

bool GraspEvaluator::form_closure(std::span<const Contact> contacts, const WrenchFrame& frame,
                                  double margin) noexcept {
  if (!build(contacts, frame, true)) {
    return false;
  }
  return is_closed(polytope_.epsilon(std::span<const Wrench>(wrenches_.data(), wrench_total_)),
                   margin);
}

namespace {

struct WrenchSet {
  std::vector<Wrench> wrenches;
  std::vector<std::size_t> counts;
  bool valid = true;
};

WrenchSet wrench_set(const GraspDescription& grasp, bool frictionless) {
  WrenchSet set;
  for (Contact contact : grasp.contacts) {
    if (frictionless) {
      contact.type = ContactType::frictionless;
    }
    const std::size_t count = wrench_count(contact, grasp.friction_edges);
    const std::size_t begin = set.wrenches.size();
    set.wrenches.resize(begin + count);
    const std::size_t written = contact_wrenches(contact, grasp.frame, grasp.friction_edges,
                                                 std::span<Wrench>(set.wrenches).subspan(begin));
    if (written == 0) {
      set.valid = false;
    }
    set.counts.push_back(written);
  }
  return set;
}

QualityResult l1_quality(const WrenchSet& set, QualityMethod method) {
  QualityResult result;
  if (!set.valid) {
    result.status = QualityStatus::invalid_input;
    return result;
  }
  if (method == QualityMethod::qhull) {
    QhullQuality qhull;
    return qhull.epsilon_and_volume<6>(set.wrenches);
  }
  ExpandingPolytope<6> polytope(set.wrenches.size());
  return polytope.epsilon_and_volume(set.wrenches);
}

}  // namespace

GraspQualityReport evaluate_grasp(const GraspDescription& grasp, QualityMethod method,
                                  GwsNorm norm) {
  GraspQualityReport report;
  const WrenchSet set = wrench_set(grasp, false);
  if (norm == GwsNorm::l1) {
    report.gws = l1_quality(set, method);
  } else if (!set.valid) {
    report.gws.status = QualityStatus::invalid_input;
  } else {
    std::vector<Wrench> sum;
    if (std::optional<std::string> error = minkowski_points(set.wrenches, set.counts, sum)) {
      report.error = std::move(error);
      report.gws.status = QualityStatus::capacity_exceeded;
      return report;
    }
    QhullQuality qhull;
    const QualityResult reference = qhull.epsilon_and_volume<6>(sum);
    if (method == QualityMethod::qhull) {
      report.gws = reference;
    } else {
      // The search touches few of the sum's vertices; 256 vertices and a
      // 200k-facet budget (about 50 MB, off-line only) report
      // capacity_exceeded rather than guess if ever too small.
      ExpandingPolytope<6> polytope(std::min<std::size_t>(sum.size(), 256), 200000);
      report.gws = polytope.epsilon_minkowski(set.wrenches, set.counts);
      report.gws.volume = reference.volume;
    }
  }
  report.force_closure = is_closed(report.gws);
  report.form_closure = is_closed(l1_quality(wrench_set(grasp, true), method));
  return report;
}

}  // namespace planner::quality
