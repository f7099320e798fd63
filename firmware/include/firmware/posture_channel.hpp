// The user's posture channels in the RT loop (issue 16 §1): raw channel
// readings (hal::PostureChannelInput) in, the posture wish the planner and
// the interaction use out.
//
// Per channel, each cycle:
//   - a fresh value that is NaN or infinite is ignored and counted
//     (invalid_values); one outside [0, 1] is clamped and counted
//     (clamped_values);
//   - no valid value for stale_after_s makes the channel dead (counted once
//     per loss in stale_losses): a dead channel wishes nothing, so with every
//     channel dead the planner works as with none;
//   - the value is smoothed (first-order low-pass, smoothing_time_constant_s)
//     and slew-limited (max_rate_per_s), so a noisy EMG amplitude does not
//     shake the wish; the first value after a channel comes alive is taken
//     as it is;
//   - its noise is estimated on line: the root mean square of each valid
//     reading's step from the smoothed value, averaged over
//     kNoiseTimeConstant_s (the wish's `noise`, for the selection's
//     hysteresis: a noisy channel does not flip the pre-shape);
//   - it maps linearly onto its eigengrasp's amplitude: 0 -> amplitude_at_0,
//     1 -> amplitude_at_1 (NaN: the eigengrasp's min / max amplitude).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "hal/clock.hpp"
#include "hal/posture_channel.hpp"
#include "planner/online/posture_wish.hpp"

namespace firmware {

struct PostureChannelMapping {
  std::string axis = "ABS_Z";  // the evdev backend's axis (an ABS_* name)
  std::uint32_t eigengrasp = 0;
  double amplitude_at_0 = std::numeric_limits<double>::quiet_NaN();
  double amplitude_at_1 = std::numeric_limits<double>::quiet_NaN();
};

struct PostureChannelConfig {
  bool enabled = false;
  // The evdev device (handctl); empty with enabled: no device of its own
  // (the simulator hands the controller one).
  std::string device;
  std::uint32_t channel_count = 1;  // 1 or 2
  std::array<PostureChannelMapping, hal::kMaxPostureChannels> channels{};
  double stale_after_s = 0.100;
  double smoothing_time_constant_s = 0.05;
  double max_rate_per_s = 2.0;  // channel units per second (0 -> 1 in 0.5 s)
  // The planner's stage-1 energy term (PostureWishEnergy) per squared
  // channel span off the wish.
  double planner_weight = 2.0;
  // The pre-shape selection: distance units per unit of wish_distance (the
  // whole channel's span off the wish counts as far as the reference's cut-off).
  double selection_weight = 1.0;
};

struct PostureChannelCounters {
  std::uint64_t readings = 0;        // fresh channel values taken
  std::uint64_t invalid_values = 0;  // NaN or infinite: ignored
  std::uint64_t clamped_values = 0;  // outside [0, 1]: clamped
  std::uint64_t stale_losses = 0;    // a live channel went dead
  std::uint64_t device_errors = 0;   // poll() said closed or io_error
};

class PostureChannelProcessor {
 public:
  static constexpr double kNoiseTimeConstant_s = 0.5;

  PostureChannelProcessor(const PostureChannelConfig& config,
                          const planner::online::EigengraspBasis& basis) noexcept;

  // One cycle: `reading` is the device's, or nullptr when poll() gave none
  // (would_block) or failed (then device_failed is true).
  // \note real-time safe
  void update(const hal::PostureChannelReading* reading, bool device_failed,
              hal::TimeNs now_ns) noexcept;

  const planner::online::PostureWish& wish() const noexcept { return wish_; }
  bool channel_live(std::size_t channel) const noexcept { return live_[channel]; }
  // The smoothed value of a live channel, in [0, 1].
  double channel_value(std::size_t channel) const noexcept { return value_[channel]; }
  const PostureChannelCounters& counters() const noexcept { return counters_; }

 private:
  PostureChannelConfig config_;
  planner::online::EigengraspBasis basis_;
  std::size_t channel_count_;
  hal::TimeNs stale_after_ns_;
  std::array<bool, hal::kMaxPostureChannels> live_{};
  std::array<double, hal::kMaxPostureChannels> value_{};   // smoothed, slew-limited
  std::array<double, hal::kMaxPostureChannels> target_{};  // the newest valid value
  std::array<hal::TimeNs, hal::kMaxPostureChannels> last_valid_ns_{};
  std::array<double, hal::kMaxPostureChannels> noise_variance_{};
  hal::TimeNs last_update_ns_ = 0;
  bool updated_once_ = false;
  planner::online::PostureWish wish_{};
  PostureChannelCounters counters_{};
};

}  // namespace firmware
