// Which solutions hold, and what tells them apart: for the bench's random
// user approaches (user_success_bench.hpp), the threaded planner runs for the
// whole time limit (not only to its first solution); every solution it holds
// then, and the first shown, is lift-tested. One line per grasp: when it
// was found, its epsilon, GWS volume, contacts, fingers and palm in
// contact, and the lift verdict with the squeeze's motion and the worst
// direction. Not a test: the tool behind issue 15's item-5 analysis.
//
// usage: [HAND=name] [TIME=seconds] hold_diagnostic [runs_per_object] [seed] [seeds 0|1] [object
// ...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "planner/closing/lift_test.hpp"
#include "planner/closing/weight_support.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/online_grasp_planner.hpp"
#include "planner/online/stage2_bench.hpp"
#include "planner/online/std_thread_executor.hpp"
#include "planner/online/user_success_bench.hpp"

namespace {

using namespace planner;
using namespace planner::online;

double support_margin(const models::HandModel& hand, closing::WeightSupport& support,
                      const TestedGrasp& grasp) {
  const std::size_t n = grasp.solution.dof_count;
  std::vector<double> joints(hand.joint_count());
  std::vector<Pose> X_ObjectLink(hand.link_count());
  hand.dofs_to_joints(std::span<const double>(grasp.solution.closed_dofs_rad.data(), n),
                      std::span<const double>(grasp.breakaway_at.data(), n), joints);
  hand.forward_kinematics_joints(joints, from_row_major(grasp.solution.X_ObjectHand), X_ObjectLink);
  std::vector<closing::ContactRecord> contacts;
  for (std::size_t c = 0; c < grasp.contact_count; ++c) {
    const GraspContactRecord& record = grasp.contacts[c];
    closing::ContactRecord contact;
    contact.position_m = Vector3(record.position_m[0], record.position_m[1], record.position_m[2]);
    contact.normal = Vector3(record.normal[0], record.normal[1], record.normal[2]);
    contact.link = record.link_index;
    contact.friction = record.friction_coefficient;
    contacts.push_back(contact);
  }
  return support.margin(contacts, X_ObjectLink, 8.0, 10);
}

void print_grasp(const models::HandModel& hand, closing::WeightSupport& support,
                 closing::LiftTest& lift_test, const char* object, std::size_t run, const char* tag,
                 const TestedGrasp& grasp, std::int64_t started_ns) {
  const std::size_t n = grasp.solution.dof_count;
  const closing::LiftTestResult lift =
      lift_test.run(from_row_major(grasp.solution.X_ObjectHand),
                    std::span<const double>(grasp.solution.closed_dofs_rad.data(), n),
                    std::span<const double>(grasp.breakaway_at.data(), n));
  int worst = -1;
  for (std::size_t d = 0; d < lift.directions_run; ++d) {
    if (!lift.held_per_direction[d]) {
      worst = static_cast<int>(d);
    }
  }
  std::printf(
      "%-9s %3zu %-6s t=%.3f eps=%.3f vol=%.4f contacts=%2u fingers=%zu links=%zu "
      "support=%.2f held=%d settle=%.1fmm/%.1fdeg max=%.1fmm/%.1fdeg faildir=%d mass=%.3f\n",
      object, run, tag, 1e-9 * static_cast<double>(grasp.tested_at_ns - started_ns),
      grasp.solution.epsilon, grasp.solution.volume, grasp.contact_count,
      lift.initial_contact_fingers, lift.initial_contact_links,
      support_margin(hand, support, grasp), lift.held ? 1 : 0, 1e3 * lift.settle_displacement_m,
      lift.settle_rotation_rad * 180 / std::numbers::pi, 1e3 * lift.max_displacement_m,
      lift.max_rotation_rad * 180 / std::numbers::pi, worst, lift.object_mass_kg);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t runs = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 4;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const bool seeds = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  UserSuccessOptions options;
  options.seed = seed;
  if (const char* time_s = std::getenv("TIME"); time_s != nullptr) {
    options.time_limit_s = std::strtod(time_s, nullptr);
  }
  for (int i = 4; i < argc; ++i) {
    options.objects.emplace_back(argv[i]);
  }
  const models::OdeThreadScope ode;
  const char* hand_name = std::getenv("HAND");  // default: the Barrett
  const models::HandModel hand = models::load_hand(hand_name != nullptr ? hand_name : "barrett");
  const SteadyMonotonicClock clock;
  StdThreadExecutor executor;
  std::size_t object_index = 0;
  for (const std::string& name : objects_or_builtins(options.objects)) {
    const models::ObjectModel object = models::make_builtin_object(name);
    closing::LiftTest lift_test(hand, object, closing::LiftTestConfig{});
    closing::WeightSupport support(hand, object, kMaxGraspContacts);
    std::mt19937_64 random(options.seed * 7919 + object_index++);
    for (std::size_t run = 0; run < runs; ++run) {
      const RandomUserApproach drawn = draw_user_approach(object, options, random);
      const UserApproach approach = user_approach(hand, object, drawn.from, drawn.standoff_m,
                                                  drawn.aim_Object, drawn.roll_rad);
      LatestValueBox<HandPoseInput> hand_box;
      LatestValueBox<SolutionSnapshot> snapshot_box;
      OnlineGraspPlanner planner(hand, object, user_run_config(options, run, seeds), clock,
                                 hand_box, snapshot_box, approach.X_ObjectWrist);
      if (!planner.start(executor)) {
        planner.stop();
        continue;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(options.time_limit_s));
      planner.stop();
      const PlannerCountersSnapshot counters = planner.pipeline().counters();
      std::printf(
          "%-9s %3zu counts elev=%.0fdeg roll=%.0fdeg shown_at=%.3f closings=%llu accepted=%llu "
          "hold_checks=%llu "
          "not_held=%llu invalid_start=%llu no_fc=%llu below=%llu capped=%llu queued=%llu "
          "idle=%llu busy=%.2fs s1steps=%llu\n",
          name.c_str(), run,
          std::asin(std::clamp(drawn.from.z(), -1.0, 1.0)) * 180 / std::numbers::pi,
          drawn.roll_rad * 180 / std::numbers::pi,
          counters.first_solution_ns < 0
              ? -1.0
              : 1e-9 * static_cast<double>(counters.first_solution_ns - counters.started_ns),
          static_cast<unsigned long long>(counters.stage2_closings),
          static_cast<unsigned long long>(counters.stage2_accepted),
          static_cast<unsigned long long>(counters.stage2_hold_checks),
          static_cast<unsigned long long>(counters.stage2_not_held),
          static_cast<unsigned long long>(counters.stage2_invalid_start),
          static_cast<unsigned long long>(counters.stage2_no_force_closure),
          static_cast<unsigned long long>(counters.stage2_below_threshold),
          static_cast<unsigned long long>(counters.stage2_capped),
          static_cast<unsigned long long>(counters.candidates_queued),
          static_cast<unsigned long long>(counters.idle_search_closings),
          1e-9 * static_cast<double>(counters.stage2_busy_ns),
          static_cast<unsigned long long>(counters.stage1_steps));
      if (counters.first_solution_ns < 0) {
        std::printf("%-9s %3zu none   closings=%llu\n", name.c_str(), run,
                    static_cast<unsigned long long>(counters.stage2_closings));
        continue;
      }
      print_grasp(hand, support, lift_test, name.c_str(), run, "first",
                  planner.pipeline().first_shown(), counters.started_ns);
      for (std::size_t i = 0; i < planner.pipeline().solution_count() && i < 6; ++i) {
        const std::string tag = "rank" + std::to_string(i);
        print_grasp(hand, support, lift_test, name.c_str(), run, tag.c_str(),
                    planner.pipeline().solution(i), counters.started_ns);
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
