// What a scenario scripts for the simulated posture channel
// (ScriptedPostureChannel, scripted_posture_channel.hpp). Plain data, so the
// scenario reader needs nothing of the devices.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace sim {

struct PostureChannelScript {
  std::uint32_t channel_count = 1;
  // [time_s, value of channel 0, value of channel 1]; sorted by time (from
  // arming, as every scenario time). Before
  // the first step, the first step's values.
  std::vector<std::array<double, 3>> schedule{{0.0, 0.5, 0.5}};
  double noise = 0.0;  // standard deviation added to every reading
  double rate_hz = 100.0;
  std::vector<std::array<double, 2>> silences_s;
  std::vector<std::array<double, 2>> nan_s;
  std::vector<std::array<double, 2>> out_of_range_s;  // readings of 1.5
};

}  // namespace sim
