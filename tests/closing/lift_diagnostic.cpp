// Why accepted grasps fail the lift test: closes the bench's stage-1
// candidates (every built-in object, 8 approaches) with GraspCheck, runs the
// lift test on every force-closure grasp and prints one line per grasp
// (epsilon, fingers in contact, initial penetration, per-direction motion)
// and a summary per epsilon threshold, so a change to the lift model or to
// acceptance is judged on data. Not a test: a tool for the issue-6 work.
//
// usage: lift_diagnostic [--hand NAME] [candidates_per_object] [joint_torque_nm]
//   [time_step_s] [gravity_m_per_s2] [self_locking 0|1]
//   [stop_when_decided 0|1] [velocity_motor 0|1] [contact_erp]
//   [contact_cfm] [solver_iterations] [soft_spin_friction 0|1]
//   [contact_surface_layer_m] [rest_window_s] [rest_drift_m]
//   [rest_drift_deg] [rest_limit_fraction] [--quiet]
// --hand: any hand load_hand() takes (default barrett). --mass-kg M gives
// every object mass M (the lift test before issue 15: 0.1), --density D every
// object density D; --settle-s, --max-displacement-m, --torque-nm,
// --self-locking 0|1, --time-step-s, --finger-link-mass-kg and
// --link-mass-per-torque (kg per N m) and --squeeze-rad (negative: none) set those
// LiftTestConfig fields (unset: the defaults, the hand's own drive). Each
// grasp's line starts with "grasp OBJECT INDEX" (INDEX: its stage-1
// candidate's place in collect_pregrasps' list), so two builds' outputs can
// be joined grasp by grasp; the last column is that lift test's thread CPU.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "planner/closing/clearance_field.hpp"
#include "planner/closing/grasp_check.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/closing/link_surface_samples.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/stage2_bench.hpp"

namespace {

double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Row {
  std::string object;
  std::size_t candidate = 0;  // index in collect_pregrasps' list
  double cpu_s = 0.0;         // thread CPU of this lift test
  double epsilon = 0.0;
  bool accepted = false;
  std::size_t check_fingers = 0;  // distinct fingers among the quality contacts
  planner::closing::LiftTestResult lift;
};

// Distinct fingers (ancestor just below the palm) among contact links.
std::size_t fingers_touching(const planner::models::HandModel& hand,
                             std::span<const planner::closing::ContactRecord> records) {
  std::vector<int> fingers;
  for (const planner::closing::ContactRecord& record : records) {
    int finger = -1;
    for (int at = record.link; at >= 0 && at != hand.palm_link();
         at = hand.links()[static_cast<std::size_t>(at)].parent_link) {
      finger = at;
    }
    if (finger >= 0 && std::find(fingers.begin(), fingers.end(), finger) == fingers.end()) {
      fingers.push_back(finger);
    }
  }
  return fingers.size();
}

}  // namespace

int main(int argc, char** argv) {
  planner::online::Stage2BenchOptions options;
  planner::closing::LiftTestConfig lift_config;
  bool quiet = false;
  std::string hand_name = "barrett";
  double mass_kg = 0.0;  // > 0: every object this mass
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quiet") == 0) {
      quiet = true;
      continue;
    }
    if (std::strcmp(argv[i], "--hand") == 0 && i + 1 < argc) {
      hand_name = argv[++i];
      continue;
    }
    if (i + 1 < argc && std::strncmp(argv[i], "--", 2) == 0) {
      const std::string flag = argv[i];
      const double number = std::atof(argv[++i]);
      if (flag == "--mass-kg") {
        mass_kg = number;
      } else if (flag == "--density") {
        lift_config.object_density_kg_per_m3 = number;
      } else if (flag == "--settle-s") {
        lift_config.settle_s = number;
      } else if (flag == "--max-displacement-m") {
        lift_config.max_displacement_m = number;
      } else if (flag == "--torque-nm") {
        lift_config.joint_torque_nm = number;
      } else if (flag == "--self-locking") {
        lift_config.self_locking_fingers = number != 0.0;
      } else if (flag == "--time-step-s") {
        lift_config.time_step_s = number;
      } else if (flag == "--finger-link-mass-kg") {
        lift_config.finger_link_mass_kg = number;
      } else if (flag == "--link-mass-per-torque") {
        lift_config.finger_link_mass_per_torque_kg_per_nm = number;
      } else if (flag == "--squeeze-rad") {
        // Negative: no servo target (backdrivable joints close without end,
        // the drive before the squeeze target).
        lift_config.backdrivable_squeeze_rad =
            number < 0.0 ? std::nullopt : std::optional<double>(number);
      } else {
        std::fprintf(stderr, "lift_diagnostic: unknown option %s\n", flag.c_str());
        return 2;
      }
      continue;
    }
    const double value = std::atof(argv[i]);
    switch (positional++) {
      case 0:
        options.candidates_per_object = static_cast<std::size_t>(value);
        break;
      case 1:
        lift_config.joint_torque_nm = value;
        break;
      case 2:
        lift_config.time_step_s = value;
        break;
      case 3:
        lift_config.gravity_m_per_s2 = value;
        break;
      case 4:
        lift_config.self_locking_fingers = value != 0.0;
        break;
      case 5:
        lift_config.stop_when_decided = value != 0.0;
        break;
      case 6:
        lift_config.velocity_motor = value != 0.0;
        break;
      case 7:
        lift_config.contact_erp = value;
        break;
      case 8:
        lift_config.contact_cfm = value;
        break;
      case 9:
        lift_config.solver_iterations = static_cast<int>(value);
        break;
      case 10:
        lift_config.soft_contact_spin_friction = value != 0.0;
        break;
      case 11:
        lift_config.contact_surface_layer_m = value;
        break;
      case 12:
        lift_config.rest_window_s = value;
        break;
      case 13:
        lift_config.rest_drift_m = value;
        break;
      case 14:
        lift_config.rest_drift_rad = value * 0.017453292519943295;
        break;
      case 15:
        lift_config.rest_limit_fraction = value;
        break;
      default:
        break;
    }
  }
  const planner::models::OdeThreadScope ode;
  const planner::models::HandModel hand = planner::models::load_hand(hand_name);
  const planner::closing::GraspCheckConfig check_config;
  std::vector<Row> rows;
  double lift_cpu_s = 0.0;
  for (const planner::models::BuiltinObjectInfo& info : planner::models::builtin_objects()) {
    const planner::models::ObjectModel object = planner::models::make_builtin_object(info.name);
    const planner::models::SignedDistanceField field(object.mesh);
    const planner::closing::ClearanceField clearance(object, field);
    const planner::closing::LinkSurfaceSamples samples(hand, check_config.closing.sample_spacing_m);
    planner::closing::GraspCheck check(hand, object, clearance, samples, check_config, nullptr);
    planner::closing::LiftTestConfig object_lift_config = lift_config;
    if (mass_kg > 0.0) {
      object_lift_config.object_density_kg_per_m3 = mass_kg / object.mass.volume_m3;
    }
    planner::closing::LiftTest lift(hand, object, object_lift_config);
    if (!quiet) {
      std::printf("object %s: volume %.1f cm^3, mass %.3f kg\n", info.name.c_str(),
                  1e6 * object.mass.volume_m3, lift.object_mass_kg());
    }
    const std::vector<planner::online::PreGrasp> pregrasps =
        planner::online::collect_pregrasps(hand, object, field, options);
    for (std::size_t candidate = 0; candidate < pregrasps.size(); ++candidate) {
      const planner::online::PreGrasp& pregrasp = pregrasps[candidate];
      const planner::closing::GraspCheckResult& checked =
          check.check(pregrasp.X_ObjectHand, pregrasp.dofs_rad);
      if (!checked.force_closure) {
        continue;
      }
      Row row;
      row.object = info.name;
      row.candidate = candidate;
      row.epsilon = checked.quality.epsilon;
      row.accepted = checked.accepted;
      row.check_fingers = fingers_touching(hand, check.contacts());
      const planner::closing::ClosingResult& closed = check.closing();
      const double start_s = thread_cpu_s();
      row.lift = lift.run(closed.X_ObjectHand, std::span(closed.dofs.data(), closed.dof_count),
                          std::span(closed.breakaway_at.data(), closed.dof_count));
      row.cpu_s = thread_cpu_s() - start_s;
      lift_cpu_s += row.cpu_s;
      rows.push_back(row);
    }
  }
  if (!quiet) {
    std::printf(
        "grasp object candidate eps acc fingers(check,lift) links pen_mm held | disp_mm/rot_deg "
        "+x -x +y -y +z -z | simulated_s cpu_ms\n");
    for (const Row& row : rows) {
      std::printf("grasp %-9s %2zu %.3f %d %zu,%zu %zu %.2f %d |", row.object.c_str(),
                  row.candidate, row.epsilon, row.accepted ? 1 : 0, row.check_fingers,
                  row.lift.initial_contact_fingers, row.lift.initial_contact_links,
                  1e3 * row.lift.initial_penetration_m, row.lift.held ? 1 : 0);
      for (std::size_t d = 0; d < 6; ++d) {
        std::printf(" %5.1f/%4.1f", 1e3 * row.lift.displacement_per_direction_m[d],
                    row.lift.rotation_per_direction_rad[d] * 57.29577951308232);
      }
      std::printf(" | %.3f s %.1f ms\n", row.lift.simulated_s, 1e3 * row.cpu_s);
    }
  }
  double simulated_s = 0.0;
  for (const Row& row : rows) {
    simulated_s += row.lift.simulated_s;
  }
  const double tests = std::max<double>(1.0, static_cast<double>(rows.size()));
  std::vector<double> cpu_s;
  for (const Row& row : rows) {
    cpu_s.push_back(row.cpu_s);
  }
  std::sort(cpu_s.begin(), cpu_s.end());
  const double median_cpu_s = cpu_s.empty() ? 0.0 : cpu_s[cpu_s.size() / 2];
  std::printf(
      "hand %s: lift tests %zu, lift CPU %.2f ms mean, %.2f ms median and %.3f s simulated per "
      "grasp (torque %s N m, step %.4f s, self-locking %s, settle %.3f s, limit %.1f mm, stop "
      "when decided %d, velocity motor %d)\n",
      hand.name().c_str(), rows.size(), 1e3 * lift_cpu_s / tests, 1e3 * median_cpu_s,
      simulated_s / tests,
      lift_config.joint_torque_nm ? std::to_string(*lift_config.joint_torque_nm).c_str() : "hand's",
      lift_config.time_step_s,
      lift_config.self_locking_fingers ? (*lift_config.self_locking_fingers ? "1" : "0") : "hand's",
      lift_config.settle_s, 1e3 * lift_config.max_displacement_m,
      lift_config.stop_when_decided ? 1 : 0, lift_config.velocity_motor ? 1 : 0);
  // Acceptance sweep: force closure and epsilon above the threshold.
  for (const double threshold : {0.0, 0.02, 0.05, 0.08, 0.1, 0.15, 0.2}) {
    std::size_t accepted = 0;
    std::size_t held = 0;
    std::size_t penetration = 0;
    std::size_t fewer_than_two_fingers = 0;
    std::array<std::size_t, 6> failed_direction{};
    for (const Row& row : rows) {
      if (row.epsilon <= threshold) {
        continue;
      }
      ++accepted;
      held += row.lift.held ? 1 : 0;
      penetration += row.lift.initial_penetration_m > lift_config.max_initial_penetration_m ? 1 : 0;
      fewer_than_two_fingers += row.check_fingers < 2 ? 1 : 0;
      for (std::size_t d = 0; d < 6; ++d) {
        failed_direction[d] += row.lift.held_per_direction[d] ? 0 : 1;
      }
    }
    std::printf(
        "eps > %.2f: accepted %3zu of %zu FC, held %3zu (%.2f), penetration>1mm %zu, <2 fingers "
        "%zu, failed +x %zu -x %zu +y %zu -y %zu +z %zu -z %zu\n",
        threshold, accepted, rows.size(), held,
        accepted > 0 ? static_cast<double>(held) / static_cast<double>(accepted) : 0.0, penetration,
        fewer_than_two_fingers, failed_direction[0], failed_direction[1], failed_direction[2],
        failed_direction[3], failed_direction[4], failed_direction[5]);
  }
  // Per object at the configured threshold.
  for (const planner::models::BuiltinObjectInfo& info : planner::models::builtin_objects()) {
    std::size_t accepted = 0;
    std::size_t held = 0;
    for (const Row& row : rows) {
      if (row.object == info.name && row.accepted) {
        ++accepted;
        held += row.lift.held ? 1 : 0;
      }
    }
    std::printf("%-10s accepted %3zu held %3zu\n", info.name.c_str(), accepted, held);
  }
  return 0;
}
