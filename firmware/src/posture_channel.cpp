// The posture channels' processing; see the header.
#include "firmware/posture_channel.hpp"

#include <algorithm>
#include <cmath>

#include "hal/time_units.hpp"

namespace firmware {

PostureChannelProcessor::PostureChannelProcessor(
    const PostureChannelConfig& config, const planner::online::EigengraspBasis& basis) noexcept
    : config_(config),
      basis_(basis),
      channel_count_(std::min<std::size_t>(config.channel_count, hal::kMaxPostureChannels)),
      stale_after_ns_(hal::seconds_to_ns(config.stale_after_s)) {}

void PostureChannelProcessor::update(const hal::PostureChannelReading* reading, bool device_failed,
                                     hal::TimeNs now_ns) noexcept {
  if (device_failed) {
    ++counters_.device_errors;
  }
  const double dt_s =
      updated_once_ ? std::max(0.0, hal::ns_to_seconds(now_ns - last_update_ns_)) : 0.0;
  last_update_ns_ = now_ns;
  updated_once_ = true;
  for (std::size_t channel = 0; channel < channel_count_; ++channel) {
    bool fresh_valid = false;
    if (reading != nullptr && ((reading->fresh_mask >> channel) & 1U) != 0) {
      ++counters_.readings;
      const double value = reading->values[channel];
      if (!std::isfinite(value)) {
        ++counters_.invalid_values;
      } else {
        if (value < 0.0 || value > 1.0) {
          ++counters_.clamped_values;
        }
        target_[channel] = std::clamp(value, 0.0, 1.0);
        if (live_[channel]) {
          const double since_s =
              std::max(0.0, hal::ns_to_seconds(now_ns - last_valid_ns_[channel]));
          const double beta = 1.0 - std::exp(-since_s / kNoiseTimeConstant_s);
          const double step = target_[channel] - value_[channel];
          noise_variance_[channel] += beta * (step * step - noise_variance_[channel]);
        }
        last_valid_ns_[channel] = now_ns;
        fresh_valid = true;
      }
    }
    if (fresh_valid && !live_[channel]) {
      live_[channel] = true;
      value_[channel] = target_[channel];  // alive again: from where the user is
      noise_variance_[channel] = 0.0;
      continue;
    }
    if (live_[channel] && now_ns - last_valid_ns_[channel] > stale_after_ns_) {
      live_[channel] = false;
      ++counters_.stale_losses;
      continue;
    }
    if (!live_[channel]) {
      continue;
    }
    const double tau_s = config_.smoothing_time_constant_s;
    const double alpha = tau_s > 0.0 ? 1.0 - std::exp(-dt_s / tau_s) : 1.0;
    const double smoothed = value_[channel] + alpha * (target_[channel] - value_[channel]);
    const double max_step = config_.max_rate_per_s > 0.0 ? config_.max_rate_per_s * dt_s
                                                         : std::numeric_limits<double>::infinity();
    value_[channel] = value_[channel] + std::clamp(smoothed - value_[channel], -max_step, max_step);
  }

  wish_ = {};
  for (std::size_t channel = 0; channel < channel_count_; ++channel) {
    const std::uint32_t k = config_.channels[channel].eigengrasp;
    if (!live_[channel] || k >= basis_.eigengrasp_count) {
      continue;
    }
    const PostureChannelMapping& mapping = config_.channels[channel];
    const double at_0 =
        std::isnan(mapping.amplitude_at_0) ? basis_.min_amplitude[k] : mapping.amplitude_at_0;
    const double at_1 =
        std::isnan(mapping.amplitude_at_1) ? basis_.max_amplitude[k] : mapping.amplitude_at_1;
    wish_.amplitudes[k] = at_0 + value_[channel] * (at_1 - at_0);
    const double span = std::abs(at_1 - at_0);
    wish_.scales[k] = span > 0.0 ? span : basis_.max_amplitude[k] - basis_.min_amplitude[k];
    wish_.wished_mask |= 1U << k;
    wish_.noise = std::max(wish_.noise, std::sqrt(noise_variance_[channel]));
  }
  wish_.weight = wish_.any() ? config_.planner_weight : 0.0;
}

}  // namespace firmware
