// The third-party BH8-282 mesh hand, its links colliding as convex hulls,
// closes on the cylinder and the mug about as well as our Barrett from the
// same pre-grasps (force-closure rate over converged closings).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "third_party_comparison.hpp"

namespace {

using planner::models::MeshLinkCollision;

class ThirdPartyBarrettClosing : public ::testing::TestWithParam<const char*> {};

TEST_P(ThirdPartyBarrettClosing, ReachesAboutOurForceClosureRateWithHulls) {
  if (!third_party::bh282_available()) {
    GTEST_SKIP() << third_party::bh282_urdf() << " is absent (shared third-party models)";
  }
  const third_party::ClosingComparison comparison(GetParam(), 48);
  ASSERT_GT(comparison.pregrasp_count(), 20u);
  const third_party::ClosingTally ours = comparison.run(false, MeshLinkCollision::convex_hull);
  const third_party::ClosingTally theirs = comparison.run(true, MeshLinkCollision::convex_hull);
  std::printf(
      "%s, %zu pre-grasps: ours %zu converged, %zu force closure (%.0f %%), %.2f ms/closing;"
      " BH8-282 hulls %zu converged, %zu force closure (%.0f %%), %.2f ms/closing\n",
      GetParam(), comparison.pregrasp_count(), ours.converged, ours.force_closure,
      100.0 * ours.force_closure_rate(), ours.cpu_ms_per_closing(), theirs.converged,
      theirs.force_closure, 100.0 * theirs.force_closure_rate(), theirs.cpu_ms_per_closing());
  EXPECT_GT(theirs.converged, comparison.pregrasp_count() / 2);
  // A few points apart at most, plus the noise of ~48 closings (one
  // closing is 2 points): 15 points.
  EXPECT_NEAR(theirs.force_closure_rate(), ours.force_closure_rate(), 0.15);
}

INSTANTIATE_TEST_SUITE_P(Objects, ThirdPartyBarrettClosing, ::testing::Values("cylinder", "mug"));

}  // namespace
