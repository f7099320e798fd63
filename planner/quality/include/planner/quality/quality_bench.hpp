// In-process timing of the epsilon paths, for `grasp-tool bench --json`:
// median CPU microseconds per call on a fixed set of 4-contact x 8-edge grasps.
#pragma once

namespace planner::quality {

struct EpsilonSpeed {
  double epsilon_fast_us_4c = 0.0;   // ExpandingPolytope<6>::epsilon, median per call
  double epsilon_qhull_us_4c = 0.0;  // QhullQuality::epsilon_and_volume, median per call
  // Qhull's epsilon and volume against the fast epsilon alone: different
  // work (kept because the README has quoted it since the start).
  double epsilon_speedup_vs_qhull = 0.0;
  // Like for like in work: both build the whole hull, epsilon and volume.
  double epsilon_volume_fast_us_4c = 0.0;        // ExpandingPolytope<6>::epsilon_and_volume
  double epsilon_volume_speedup_vs_qhull = 0.0;  // qhull eps+volume / fast eps+volume
  // Like for like in result: epsilon alone, Qhull with its fastest options
  // that still give the exact hull (QhullQuality::epsilon).
  double epsilon_qhull_fastest_us_4c = 0.0;
  double epsilon_speedup_vs_qhull_fastest = 0.0;  // qhull fastest / fast epsilon
  // Largest disagreement over the grasps, relative to Qhull's value: a
  // check that the timed calls compute the same thing.
  double epsilon_max_relative_difference = 0.0;  // fast vs Qhull, both option sets
  double volume_max_relative_difference = 0.0;   // fast vs Qhull
};

// Times `rounds` rounds over the same 16 force-closure grasps (seeded; the
// grasps of BM_EpsilonFast/4) in this thread's CPU time and returns the
// medians over rounds.
EpsilonSpeed measure_epsilon_speed(int rounds = 31);

}  // namespace planner::quality
