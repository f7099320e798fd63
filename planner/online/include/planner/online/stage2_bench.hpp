// Stage-2 and whole-system figures for `grasp-tool bench --json` and
// tests/closing/closing_bench: closing checks per second on one core, time
// to the first force-closure solution of the real threaded planner from a
// new approach direction, lift-test success of the accepted solutions and
// force-closure rates per object material, and the stage-1 energy space's
// effect on stage 2 (3-D vs 6-D). Not real-time code: loads the Barrett
// hand and the built-in objects and times with steady_clock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/core/pose.hpp"
#include "planner/models/hand_model.hpp"
#include "planner/models/object_model.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/closing_grasp_tester.hpp"
#include "planner/online/executor.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/planner_counters.hpp"
#include "planner/search/potential_quality_energy.hpp"

namespace planner::online {

// The wrist as `grasp-tool plan` places it: 15 cm from `center_Object` along
// the unit direction `from` (object towards hand), approach axis pointing at
// the centre, hand x as close to object +z as possible.
// roll_rad turns the hand about its approach axis from there (a user's
// wrist roll).
Pose wrist_pose_towards(const models::HandModel& hand, const Vector3& center_Object,
                        const Vector3& from, double distance_m = 0.15, double roll_rad = 0.0);

// How far short of the object a user's palm is when a new approach starts
// (see user_approach): the paper's sequence is initial approach, finger
// pre-shaping from the planner, continued approach, close (Fig. 2a), so the
// planner starts with the hand some way off. 8 cm: the open fingers at the
// planner's start posture reach about 16 mm ahead of the palm, so on compact
// objects the whole hand starts clear (user_approach_test checks no contact).
// The choice follows that sequence, not a measured optimum: on the three
// hardest objects (book, torus, airplane; 24 runs, 3 s limit, before stage
// 2's refinement) 5 cm solved 20, 8 cm 19 (noise), the fixed 15 cm from the
// centre 10.
inline constexpr double kUserApproachStandoff_m = 0.08;

// Where a user would start an approach from `from`: pointing at the
// object's centre along `from`, the palm standoff_m short of where it would
// first touch the object when slid in along its approach axis. Where the
// palm would touch an obstacle (table, stand) first, the direction is
// raised in 5 deg steps (same azimuth) until it reaches the object first.
// Why not `grasp-tool plan`'s fixed 15 cm from the centre: that puts the
// palm on or inside large objects (the airplane's wings reach 17 cm from
// its centre, the book's edge touches the tilted palm at 16 cm) and leaves
// small ones 11 cm away. Why raise: for table-top objects lower than the
// palm is wide, a level approach puts the palm into the table on its way
// (the 8 cm sphere: palm rim 5 cm below the table top), and the planner's
// cone pivots about the palm, so it cannot reach the object from there; a
// real user comes from a little higher.
struct UserApproach {
  Pose X_ObjectWrist = Pose::Identity();
  double elevation_deg = 0.0;  // of the direction used, above the object's xy plane
  double distance_m = 0.15;    // wrist to the object's centre
  bool raised = false;         // the direction was raised above `from`
  bool clear = false;          // false: no clear path found (plan-command pose kept)
};
UserApproach user_approach(const models::HandModel& hand, const models::ObjectModel& object,
                           const Vector3& from, double standoff_m = kUserApproachStandoff_m);
// The same, pointing at aim_Object (not the centre of mass) with the wrist
// rolled by roll_rad about the approach axis.
UserApproach user_approach(const models::HandModel& hand, const models::ObjectModel& object,
                           const Vector3& from, double standoff_m, const Vector3& aim_Object,
                           double roll_rad);

// The benchmark's 8 approach directions (object frame, towards the hand):
// 4 level (azimuth 0, 90, 180, 270 deg), 3 at 45 deg elevation (azimuth 45,
// 165, 285 deg) and straight from above. None from below the support.
std::vector<Vector3> bench_approach_directions();

struct Stage2BenchOptions {
  // Empty: every built-in object (models::builtin_objects()).
  std::vector<std::string> objects;
  // Time to first solution: planner threads as `grasp-tool plan` (0 = the
  // default, every core but one), per-run limit; a run without a solution
  // counts as the limit (censored, so the median and p95 are lower bounds
  // of the true ones when runs fail, never flattered).
  std::size_t tester_threads = 0;
  double time_limit_s = 1.0;
  std::uint64_t seed = 1;
  // Closing throughput and material rates: stage-1 candidates collected per
  // object (over the 8 directions), each closed once per material.
  std::size_t candidates_per_object = 24;
  std::size_t stage1_steps_per_direction = 1500;
  // Stage-1 energy space of collect_pregrasps (the planner's default: 3-D
  // force space; measure_energy_space_effect() sets both in turn).
  search::PotentialQualitySpace stage1_energy_space = search::PotentialQualitySpace::force_3d;
  // Time to first solution from user_approach() poses (default) or from the
  // plan-command poses as they are (the palm may start inside the table or
  // the object).
  bool user_holdable_approaches = true;
  // Stage 2's local refinement in the timed runs (the planner's default).
  GraspRefinementConfig refinement;
  // The testers' idle searches in the timed runs (the planner's default).
  bool tester_idle_search = OnlineGraspPlannerConfig{}.tester_idle_search;
  // Lift test on up to this many accepted solutions per timed run.
  std::size_t lift_tests_per_run = 2;
  bool run_lift_tests = true;
};

struct PreGrasp {
  Pose X_ObjectHand = Pose::Identity();
  std::vector<double> dofs_rad;
};

// Stage-1 candidates from every bench direction (options.seed + direction,
// options.stage1_steps_per_direction each, options.stage1_energy_space),
// best first per direction, interleaved so a short list still covers the
// directions; at most options.candidates_per_object.
std::vector<PreGrasp> collect_pregrasps(const models::HandModel& hand,
                                        const models::ObjectModel& object,
                                        const models::SignedDistanceField& field,
                                        const Stage2BenchOptions& options);

struct MaterialForceClosureRate {
  std::string material;
  double fingertip_friction = 0.0;  // rubber fingertip on this material
  double palm_friction = 0.0;       // the hand's palm material on this one
  std::size_t closings = 0;         // converged closings
  std::size_t force_closure = 0;    // of which had force closure
  std::size_t accepted = 0;         // of which also passed the epsilon threshold
  double force_closure_rate = 0.0;  // force_closure / closings
};

struct Stage2Bench {
  // One thread, GraspCheck::check (approach + close + contacts + exact
  // epsilon) on stage-1 candidates, default material, per CPU second of that
  // thread (the machine is shared; wall-clock rates fall with the load).
  double stage2_closings_per_s = 0.0;
  double stage2_closings_per_wall_s = 0.0;
  std::size_t stage2_closings_timed = 0;
  // Whole system, threaded.
  double time_to_first_solution_s_median = 0.0;
  double time_to_first_solution_s_p95 = 0.0;
  std::size_t runs = 0;
  std::size_t runs_solved = 0;
  // Rejection reasons summed over the timed runs.
  std::uint64_t stage2_closings = 0;
  std::uint64_t stage2_accepted = 0;
  std::uint64_t stage2_invalid_start = 0;
  std::uint64_t stage2_no_force_closure = 0;
  std::uint64_t stage2_below_threshold = 0;
  std::uint64_t stage2_invalid_posture = 0;
  std::uint64_t stage2_refinement_closings = 0;  // GraspRefinementConfig
  std::uint64_t stage2_refined_accepted = 0;
  std::uint64_t stage2_capped = 0;
  // Closings of the testers' own (idle) searches' candidates, and the share
  // of the timed runs' wall time the testers were testing.
  std::uint64_t idle_search_closings = 0;
  double tester_busy_fraction = 0.0;
  std::vector<double> run_wall_s;     // per run, start() to the end of stop()
  std::uint64_t stage1_restarts = 0;  // OnlinePlannerConfig::restart_without_solution_ns
  // Runs whose direction user_approach() raised; runs without any clear
  // path (the plan-command pose was used); the wrist's distance from the
  // object's centre at the start (median).
  std::size_t approaches_raised = 0;
  std::size_t approaches_not_clear = 0;
  double approach_elevation_deg_median = 0.0;  // over the runs, as used
  double approach_distance_m_median = 0.0;
  // Lift test of accepted solutions (NaN-free: 0 when none were tested).
  double lift_success_rate = 0.0;
  std::size_t lift_tests = 0;
  std::size_t lift_held = 0;
  std::size_t lift_tests_refined = 0;  // of those, on grasps from stage 2's refinement
  std::size_t lift_held_refined = 0;
  double lift_cpu_s_per_test = 0.0;  // CPU of the testing thread, mean per lift test
  std::vector<MaterialForceClosureRate> force_closure_by_material;
  // Per object: runs solved of runs (same order as the objects run).
  std::vector<std::string> object_names;
  std::vector<std::size_t> object_runs_solved;
  std::vector<std::size_t> object_lift_tests;  // lift tests and holds per object
  std::vector<std::size_t> object_lift_held;
  // Every run in order (object-major, then bench direction): time to the
  // first solution, or a negative value when the run found none.
  std::vector<double> run_first_solution_s;
  // and the planner's counters at the end of the run (same order).
  std::vector<PlannerCountersSnapshot> run_counters;
};

// What the stage-1 energy space does to stage 2 (issue 5): candidates
// collected as collect_pregrasps does (same seeds, steps and count per
// object) in one space, each closed once with the default GraspCheck
// (default material). Rates are over the converged closings (0 when none).
struct EnergySpaceEffect {
  std::string space;  // "force_3d" or "wrench_6d"
  std::size_t objects = 0;
  std::size_t candidates = 0;       // collected (at most candidates_per_object each)
  std::size_t closings = 0;         // converged closings
  std::size_t force_closure = 0;    // of which had force closure
  std::size_t accepted = 0;         // of which also passed the epsilon threshold
  double force_closure_rate = 0.0;  // force_closure / closings
  double accepted_rate = 0.0;       // accepted / closings
  // Thread CPU of the stage-1 collection (all objects x 8 directions x
  // stage1_steps_per_direction steps), and per collected candidate.
  double stage1_cpu_s = 0.0;
  double stage1_cpu_s_per_candidate = 0.0;
  std::size_t stage1_steps = 0;  // annealing steps run in total
};
struct EnergySpaceComparison {
  EnergySpaceEffect force_3d;
  EnergySpaceEffect wrench_6d;
};
// options.stage1_energy_space is ignored (both are measured); single thread.
EnergySpaceEffect measure_energy_space_effect(const Stage2BenchOptions& options,
                                              search::PotentialQualitySpace space);
EnergySpaceComparison measure_energy_space_effects(const Stage2BenchOptions& options = {});

// Closing throughput and the per-material rates only (no threads).
Stage2Bench measure_stage2_closings(const Stage2BenchOptions& options = {});

// Time to first solution and lift success with the threaded planner on
// `executor`; fills the fields measure_stage2_closings does not.
void measure_time_to_first_solution(Executor& executor, const Stage2BenchOptions& options,
                                    Stage2Bench& result);

}  // namespace planner::online
