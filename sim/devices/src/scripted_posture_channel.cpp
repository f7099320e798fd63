// The simulated posture channel; see the header.
#include "sim/scripted_posture_channel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "hal/time_units.hpp"

namespace sim {

namespace {

bool in_any_window(const std::vector<std::array<double, 2>>& windows, double time_s) noexcept {
  return std::any_of(windows.begin(), windows.end(), [time_s](const std::array<double, 2>& w) {
    return time_s >= w[0] && time_s < w[1];
  });
}

}  // namespace

ScriptedPostureChannel::ScriptedPostureChannel(const hal::Clock& clock, PostureChannelScript script,
                                               std::uint64_t seed, hal::TimeNs time_origin_ns)
    : clock_(clock),
      script_(std::move(script)),
      random_(seed),
      period_ns_(hal::seconds_to_ns(1.0 / std::max(script_.rate_hz, 1e-3))),
      time_origin_ns_(time_origin_ns) {
  script_.channel_count =
      std::clamp<std::uint32_t>(script_.channel_count, 1, hal::kMaxPostureChannels);
}

double ScriptedPostureChannel::scripted_value(std::size_t channel, double time_s) const noexcept {
  if (script_.schedule.empty() || channel >= hal::kMaxPostureChannels) {
    return 0.0;
  }
  const std::array<double, 3>* step = &script_.schedule.front();
  for (const std::array<double, 3>& candidate : script_.schedule) {
    if (candidate[0] <= time_s) {
      step = &candidate;
    }
  }
  return (*step)[1 + channel];
}

hal::Status ScriptedPostureChannel::poll(hal::PostureChannelReading& reading) noexcept {
  const hal::TimeNs now_ns = clock_.now_ns();
  if (now_ns < next_sample_ns_) {
    return hal::Status::would_block;
  }
  // On time: the next period; late (the first poll): a period from now.
  next_sample_ns_ = std::max(next_sample_ns_, now_ns - period_ns_) + period_ns_;
  const double time_s = hal::ns_to_seconds(now_ns - time_origin_ns_);
  if (in_any_window(script_.silences_s, time_s)) {
    return hal::Status::would_block;
  }
  for (std::size_t channel = 0; channel < script_.channel_count; ++channel) {
    double value = scripted_value(channel, time_s) + script_.noise * noise_(random_);
    if (in_any_window(script_.nan_s, time_s)) {
      value = std::numeric_limits<double>::quiet_NaN();
    } else if (in_any_window(script_.out_of_range_s, time_s)) {
      value = 1.5;
    }
    reading.values[channel] = value;
  }
  reading.fresh_mask = (1U << script_.channel_count) - 1U;
  reading.time_ns = now_ns;
  return hal::Status::ok;
}

}  // namespace sim
