// Points spread over each hand link's collision surface (link frame), and a
// bounding sphere per link: what the closing check measures clearances at and
// bounds link speeds with. Built once per hand; immutable, shared by threads.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"

namespace planner::closing {

// A run of neighbouring samples [begin, end) and a sphere holding them (plus
// the half-spacing a curved surface bulges between samples), so a clearance
// query can skip the run with one lookup when the sphere is far enough.
struct SampleCluster {
  std::size_t begin = 0;
  std::size_t end = 0;
  Vector3 center_Link = Vector3::Zero();
  double radius_m = 0.0;
};

struct LinkSamples {
  std::vector<Vector3> points_Link;  // empty for links without collision shapes
  Vector3 center_Link = Vector3::Zero();
  double radius_m = 0.0;  // every point of the link's shapes is within it
  // Cover points_Link in order (points are stored cluster by cluster).
  std::vector<SampleCluster> clusters;
};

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
