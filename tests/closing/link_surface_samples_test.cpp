// Link surface samples and their clusters: every sample in exactly one
// cluster, clusters no larger than asked, every sample inside its cluster's
// sphere with the half-spacing bulge to spare, and the clusters inside the
// link's own sphere (so a cluster bound is never looser than the link's).
#include "planner/closing/link_surface_samples.hpp"

#include <gtest/gtest.h>

#include "planner/models/hand_loader.hpp"

namespace {

using planner::closing::LinkSamples;
using planner::closing::LinkSurfaceSamples;
using planner::closing::SampleCluster;

TEST(LinkSurfaceSamples, ClustersPartitionEveryLinksSamples) {
  constexpr double kSpacing_m = 0.004;
  constexpr std::size_t kClusterSize = 16;
  for (const char* name : {"barrett", "human", "dlr", "robonaut"}) {
    const planner::models::HandModel hand = planner::models::load_hand(name);
    const LinkSurfaceSamples samples(hand, kSpacing_m, 256, kClusterSize);
    for (std::size_t l = 0; l < samples.link_count(); ++l) {
      const LinkSamples& link = samples.link(l);
      std::size_t next = 0;
      for (const SampleCluster& cluster : link.clusters) {
        ASSERT_EQ(cluster.begin, next) << name << " link " << l;
        ASSERT_GT(cluster.end, cluster.begin);
        EXPECT_LE(cluster.end - cluster.begin, kClusterSize);
        for (std::size_t i = cluster.begin; i < cluster.end; ++i) {
          EXPECT_LE((link.points_Link[i] - cluster.center_Link).norm() + 0.5 * kSpacing_m,
                    cluster.radius_m + 1e-12);
          EXPECT_LE((link.points_Link[i] - link.center_Link).norm() + 0.5 * kSpacing_m,
                    link.radius_m + 1e-12);
        }
        next = cluster.end;
      }
      EXPECT_EQ(next, link.points_Link.size()) << name << " link " << l;
      if (link.points_Link.size() > kClusterSize) {
        EXPECT_GE(link.clusters.size(), 2u);
      }
    }
  }
}

TEST(LinkSurfaceSamples, RejectsAnEmptyClusterSize) {
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  EXPECT_THROW(LinkSurfaceSamples(hand, 0.004, 256, 0), std::invalid_argument);
}

}  // namespace
