// What the user gets, measured: for random approaches a user would make
// (aim point off the centre of mass, wrist roll, 5-15 cm standoff, the table
// respected), the real threaded planner runs until it shows a grasp or the
// time limit passes; the run is a user success when a grasp was shown within
// the limit, that first-shown grasp is valid (no link more than 1 mm inside
// the object, by a method independent of the planner: ray-parity containment
// of link volume samples against the mesh) and it holds the lift test.
// Unsolved runs are failures. Rates carry Wilson 95 % intervals, per object
// and overall, with the stage-1 seed pre-grasps on and off.
// Not real-time code (grasp-tool bench).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/mesh_containment.hpp"
#include "planner/models/object_model.hpp"
#include "planner/online/bench_support.hpp"
#include "planner/online/executor.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/tested_grasp.hpp"

namespace planner::online {

// The deepest link volume sample inside the mesh, by containment (ray
// parity, three axes' majority) and the exact distance of the samples found
// inside; samples on a spacing_m grid through every link shape whose
// bounding sphere meets the mesh's bounds. Stops once a sample deeper than
// stop_above_m is found.
struct ContainmentDepth {
  double depth_m = 0.0;
  int link = -1;
  std::size_t samples_inside = 0;
};
ContainmentDepth deepest_link_sample_inside(const models::HandModel& hand,
                                            std::span<const Pose> X_ObjectLink,
                                            const models::MeshContainment& containment,
                                            double spacing_m, double stop_above_m);

struct UserSuccessOptions {
  std::vector<std::string> objects;  // empty: every built-in object
  std::size_t runs_per_object = 17;  // 12 built-ins: 204 runs per mode
  double time_limit_s = 1.0;
  std::uint64_t seed = 1;
  std::size_t tester_threads = 0;    // 0: the planner's default
  double aim_offset_fraction = 0.3;  // of the object's max radius, uniform in a ball
  double roll_max_rad = 1.5707963267948966;
  double standoff_min_m = 0.05;
  double standoff_max_m = 0.15;
  // Directions from level to straight above, uniform in angle: users reach
  // low, flat objects (the book, the torus on the table) from above.
  double max_elevation_deg = 90.0;
  double max_link_depth_m = 0.001;  // validity bound
  double check_spacing_m = 0.0015;  // the containment check's sample grid
  bool run_lift_tests = true;
  // The planner's hold check (HoldCheckConfig), as the firmware ships it.
  // With it on, the bench's lift test of the first-shown grasp repeats the
  // planner's own (same physics, same posture): a held verdict then tests
  // the pipeline (the shown grasp is one that was checked), not the physics.
  bool hold_check = true;
};

// One random approach as the bench draws it (direction, aim point, roll,
// standoff; see UserSuccessOptions), for user_approach().
struct RandomUserApproach {
  Vector3 from;
  Vector3 aim_Object;
  double roll_rad = 0.0;
  double standoff_m = 0.0;
};
RandomUserApproach draw_user_approach(const models::ObjectModel& object,
                                      const UserSuccessOptions& options, std::mt19937_64& random);

// The planner configuration of a bench run: its seed from the options' and
// the run's, the tester threads, the stage-1 seed pre-grasps on or off.
OnlineGraspPlannerConfig user_run_config(const UserSuccessOptions& options, std::size_t run,
                                         bool seeds);

// The closed posture of a tested grasp (with its breakaway values): joint
// values into `joints`, link poses in the object frame into X_ObjectLink.
bool closed_link_poses(const models::HandModel& hand, const TestedGrasp& grasp,
                       std::vector<double>& joints, std::vector<Pose>& X_ObjectLink);

struct UserSuccessObject {
  std::string name;
  std::size_t runs = 0;
  std::size_t solved = 0;     // a grasp shown within the limit
  std::size_t valid = 0;      // of which the first shown passed the containment check
  std::size_t held = 0;       // of which it also held the lift test
  std::size_t successes = 0;  // = held (solved, valid and held)
  WilsonInterval success;
};

struct UserSuccessMode {
  bool seeds = true;
  std::vector<UserSuccessObject> objects;
  std::size_t runs = 0;
  std::size_t successes = 0;
  WilsonInterval success;
  double time_to_first_solution_s_median = 0.0;  // unsolved runs count as the limit
  double time_to_first_solution_s_p95 = 0.0;
  std::size_t solved = 0;
  std::size_t lift_tests = 0;
  std::size_t lift_held = 0;
  // Every solution of every run (the first shown and the final list):
  // checked by containment; how many had a link over the bound, the deepest.
  std::size_t solutions_checked = 0;
  std::size_t solutions_invalid = 0;
  double deepest_link_depth_m = 0.0;
  std::uint64_t stage2_invalid_posture = 0;  // rejected by the planner's own check
  std::uint64_t stage2_not_held = 0;         // rejected by its hold check
  std::uint64_t stage2_hold_checks = 0;
  std::uint64_t stage2_closings = 0;
  double check_cpu_s = 0.0;  // the containment checks' CPU (not in the timed runs)
  // The epsilon of each run's first-shown grasp (solved runs), and the
  // median of it.
  std::vector<double> first_shown_epsilons;
  // Every run's time to its first shown grasp (unsolved: the limit).
  std::vector<double> first_shown_times_s;
  double first_shown_epsilon_median = 0.0;
};

UserSuccessMode measure_user_success(Executor& executor, const UserSuccessOptions& options,
                                     bool seeds);

}  // namespace planner::online
