// Fuzzes handctl's configuration reader (a YAML file from the engineer
// deploying the hand): any text. Checks that a refused file says where and
// why (the source name, a line, a problem), and that an accepted one holds
// only what the controller can run with: a finite positive loop rate, finite
// DOF limits in order with the open posture inside them, positive rate
// limits, a close torque within its maximum, positive watchdog periods, and
// the tracker settings the parser promises.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "firmware/config_parser.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
namespace {

bool positive(double value) {
  return std::isfinite(value) && value > 0.0;
}

}  // namespace

int controller_config_one_input(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const firmware::ConfigResult result = firmware::parse_config(text, "fuzz.yaml");
  if (!result.ok()) {
    const std::string message = result.error.message();
    check(message.rfind("fuzz.yaml", 0) == 0 && message.size() > 10);
    return 0;
  }
  const firmware::ControllerConfig& config = *result.config;
  check(positive(config.rate_hz) && positive(config.period_s()));
  check(!config.dofs.empty());
  for (const firmware::DofConfig& dof : config.dofs) {
    const firmware::DofLimits& limits = dof.limits;
    check(std::isfinite(limits.min_rad) && std::isfinite(limits.max_rad));
    check(limits.min_rad < limits.max_rad);
    check(dof.open_rad >= limits.min_rad && dof.open_rad <= limits.max_rad);
    check(positive(limits.max_velocity_rad_s) && positive(limits.max_acceleration_rad_s2) &&
          positive(limits.max_step_rad));
  }
  check(std::isfinite(config.close_torque_nm) && config.close_torque_nm >= 0.0);
  check(std::isfinite(config.max_close_torque_nm) &&
        config.close_torque_nm <= config.max_close_torque_nm);
  check(positive(config.watchdogs.tracker_silent_s) && positive(config.watchdogs.planner_stall_s));
  check(config.tracker.baud >= 2400 && config.tracker.baud <= 115200);
  check(config.tracker.range_in == 36.0 || config.tracker.range_in == 72.0 ||
        config.tracker.range_in == 144.0);
  check(config.tracker.format == "position-angles" || config.tracker.format == "position-matrix");
  check(positive(config.planner.slice_s) && positive(config.planner.object_scale));
  check(config.recovery.open_presses <= firmware::RecoveryConfig::kMaxOpenPresses);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::controller_config_one_input(data, size);
}
#endif
