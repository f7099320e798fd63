// Fuzzes handsim's scenario reader (a YAML file from the researcher): any
// text. Checks that a refused scenario throws the reader's one error type
// naming the file, never anything else, and that an accepted one is inside
// the ranges scenario_loader.cpp documents: at least one approach
// direction of finite, non-zero length, a duration and user speeds in range, fault
// probabilities in [0, 1], tracker silences that end after they start.
#include <cmath>
#include <string>
#include <string_view>

#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"
#include "sim/scenario_loader.hpp"

namespace hand_fuzz {

int scenario_one_input(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sim::Scenario scenario;
  try {
    scenario = sim::parse_scenario(text, "fuzz.yaml");
  } catch (const sim::ScenarioError& error) {
    check(std::string(error.what()).rfind("fuzz.yaml", 0) == 0);
    return 0;
  }
  check(!scenario.approaches_from.empty());
  for (const auto& direction : scenario.approaches_from) {
    // Any length (the simulator normalises it), but one that normalises.
    const double norm = std::hypot(direction[0], direction[1], direction[2]);
    check(std::isfinite(norm) && norm >= 1e-9);
  }
  check(scenario.duration_s >= 0.1 && scenario.duration_s <= 36000.0);
  if (scenario.rate_hz) {
    check(*scenario.rate_hz >= 50.0 && *scenario.rate_hz <= 2000.0);
  }
  check(scenario.user.speed_m_per_s >= 0.001 && scenario.user.speed_m_per_s <= 1.0);
  check(scenario.user.turn_rad_per_s >= 0.01 && scenario.user.turn_rad_per_s <= 10.0);
  check(scenario.user.cycles >= 1);
  check(scenario.tracker.byte_drop_probability >= 0.0 &&
        scenario.tracker.byte_drop_probability <= 1.0);
  check(scenario.tracker.position_noise_m >= 0.0 && scenario.tracker.position_noise_m <= 0.1);
  check(scenario.tracker.drift_m_per_s >= 0.0 && scenario.tracker.drift_m_per_s <= 0.1);
  check(scenario.tracker.dropout_rate_hz >= 0.0 && scenario.tracker.dropout_rate_hz <= 50.0);
  check(scenario.tracker.max_dropout_s > 0.0 && scenario.tracker.max_dropout_s <= 2.0);
  check(scenario.user.arm_lag.natural_frequency_hz == 0.0 ||
        (scenario.user.arm_lag.natural_frequency_hz >= 0.1 &&
         scenario.user.arm_lag.natural_frequency_hz <= 50.0));
  check(scenario.user.arm_lag.damping_ratio >= 0.05 && scenario.user.arm_lag.damping_ratio <= 2.0);
  for (const auto* windows : {&scenario.tracker.silences_s, &scenario.tracker.garbage_s,
                              &scenario.tracker.wrong_baud_s}) {
    check(windows->size() <= 8);  // the simulator's fixed capacity
    for (const auto& window : *windows) {
      check(std::isfinite(window[0]) && window[0] >= 0.0 && window[1] > window[0]);
    }
  }
  check(std::isfinite(scenario.tracker.wrong_baud_ratio) &&
        scenario.tracker.wrong_baud_ratio > 0.0);
  check(scenario.can.silent_puck <= 3 && scenario.can.late_puck <= 3);
  check(scenario.can.late_reply_s >= 0.0 && scenario.can.late_reply_s <= 1.0);
  check(scenario.can.error_burst_count >= 1 && scenario.can.foreign_frame_count >= 1);
  if (scenario.expect.max_reaction_s) {
    check(*scenario.expect.max_reaction_s >= 0.0);
  }
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::scenario_one_input(data, size);
}
#endif
