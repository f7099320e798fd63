// Points spread over each hand link's collision surface (link frame), and a
// bounding sphere per link: what the closing check measures clearances at and
// bounds link speeds with. Built once per hand; immutable, shared by threads.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"

namespace planner::closing {

// A run of neighbouring samples [begin, end) and a sphere holding them and
// the surface they cover, so a clearance query can skip the run with one
// lookup when the sphere is far enough.
struct SampleCluster {
  std::size_t begin = 0;
  std::size_t end = 0;
  Vector3 center_Link = Vector3::Zero();
  double radius_m = 0.0;
  // Every point of the link's surface is within its cluster's cover_m of one
  // of that cluster's samples (the largest covering radius of the sampled
  // shapes the cluster's points came from), so the nearest sample's distance
  // minus cover_m bounds the covered surface's distance from below.
  double cover_m = 0.0;
};

struct LinkSamples {
  std::vector<Vector3> points_Link;  // empty for links without collision shapes
  Vector3 center_Link = Vector3::Zero();
  double radius_m = 0.0;  // every point of the link's shapes is within it
  // The spacing the link was sampled at: the asked one, or coarser where the
  // per-link point budget made it grow (the Barrett palm).
  double spacing_m = 0.0;
  // Cover points_Link in order (points are stored cluster by cluster).
  std::vector<SampleCluster> clusters;
};

// A lower bound on the distance from the link's surface, at X_ObjectLink, to
// what `distance` measures (object frame, 1-Lipschitz). A cluster whose
// sphere bound reaches enough_m is not visited: callers that cap their step
// treat any value past enough_m alike. The result is exact (the minimum over
// every cluster) whenever it is below enough_m, and at least enough_m
// otherwise, so a caller that only needs to know whether a link beats a
// bound it already has may pass that bound as enough_m. \note allocation-free.
template <typename Distance>
double link_clearance_lower_bound_m(const LinkSamples& samples, const Pose& X_ObjectLink,
                                    const Distance& distance, double enough_m) noexcept {
  // The bounding sphere gives a bound from one lookup; the samples are
  // visited only when the link is close enough for it to limit the step.
  const double sphere_bound = distance(X_ObjectLink * samples.center_Link) - samples.radius_m;
  if (sphere_bound >= enough_m) {
    return sphere_bound;
  }
  // Branch and bound over the clusters, nearest sphere bound first: a
  // cluster's value is never below its sphere bound, so once the next bound
  // reaches the smallest value found, no later cluster can lower it. Same
  // minimum as visiting every cluster, with far fewer lookups when one side
  // of the link faces the object (the closing's common case; callgrind: the
  // lookups were 41 % of a closing's instructions before this order).
  constexpr std::size_t kMaxOrderedClusters = 64;
  const std::size_t count = samples.clusters.size();
  std::array<std::pair<double, std::uint32_t>, kMaxOrderedClusters> order;
  const std::size_t ordered = std::min(count, kMaxOrderedClusters);
  for (std::size_t c = 0; c < ordered; ++c) {
    const SampleCluster& cluster = samples.clusters[c];
    order[c] = {distance(X_ObjectLink * cluster.center_Link) - cluster.radius_m,
                static_cast<std::uint32_t>(c)};
  }
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(ordered));
  double clearance = std::numeric_limits<double>::infinity();
  const auto visit = [&](const SampleCluster& cluster, double cluster_bound) {
    if (cluster_bound >= enough_m) {
      clearance = std::min(clearance, cluster_bound);
      return;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = cluster.begin; i < cluster.end; ++i) {
      nearest = std::min(nearest, distance(X_ObjectLink * samples.points_Link[i]));
    }
    clearance = std::min(clearance, std::max(nearest - cluster.cover_m, cluster_bound));
  };
  for (std::size_t k = 0; k < ordered && order[k].first < clearance; ++k) {
    visit(samples.clusters[order[k].second], order[k].first);
  }
  // Links with more clusters than the ordered ones (none of the built-in
  // hands) visit the rest in stored order.
  for (std::size_t c = ordered; c < count; ++c) {
    const SampleCluster& cluster = samples.clusters[c];
    visit(cluster, distance(X_ObjectLink * cluster.center_Link) - cluster.radius_m);
  }
  return std::max(clearance, sphere_bound);
}

class LinkSurfaceSamples {
 public:
  // spacing_m: target distance between neighbouring samples; at most
  // max_points_per_link per link (the spacing grows to fit).
  // Clusters hold at most max_points_per_cluster samples (median splits
  // along the longest extent).
  LinkSurfaceSamples(const models::HandModel& hand, double spacing_m,
                     std::size_t max_points_per_link = 256,
                     std::size_t max_points_per_cluster = 16);

  const LinkSamples& link(std::size_t index) const noexcept { return links_[index]; }
  std::size_t link_count() const noexcept { return links_.size(); }
  std::size_t total_points() const noexcept;

 private:
  std::vector<LinkSamples> links_;
};

}  // namespace planner::closing
