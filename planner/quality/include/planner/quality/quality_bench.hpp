// In-process timing of the epsilon paths, for `grasp-tool bench --json`:
// median CPU microseconds per call on a fixed set of 4-contact x 8-edge grasps.
#pragma once

namespace planner::quality {

struct EpsilonSpeed {
  double epsilon_fast_us_4c = 0.0;        // ExpandingPolytope<6>::epsilon, median per call
  double epsilon_qhull_us_4c = 0.0;       // QhullQuality::epsilon_and_volume, median per call
  double epsilon_speedup_vs_qhull = 0.0;  // qhull / fast
};

// Times `rounds` rounds over the same 16 force-closure grasps (seeded; the
// grasps of BM_EpsilonFast/4) in this thread's CPU time and returns the
// medians over rounds.
EpsilonSpeed measure_epsilon_speed(int rounds = 31);

}  // namespace planner::quality
