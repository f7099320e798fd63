// A simulated posture channel (issue 16 §1): the user's EMG amplitude or
// trigger as a scenario scripts it. The value follows a schedule (each step
// holds from its time on), sampled at rate_hz with Gaussian noise, and the
// faults a real channel has: silences (no readings: the controller's
// staleness timer), NaN readings and out-of-range readings, each in
// [start_s, end_s) windows; every time counted from time_origin_ns of the
// clock (a session's arming).
//
// Threads: poll() on the RT thread only. Allocation-free after construction.
#pragma once

#include <cstdint>
#include <random>

#include "hal/clock.hpp"
#include "hal/posture_channel.hpp"
#include "sim/posture_channel_script.hpp"

namespace sim {

class ScriptedPostureChannel final : public hal::PostureChannelInput {
 public:
  ScriptedPostureChannel(const hal::Clock& clock, PostureChannelScript script, std::uint64_t seed,
                         hal::TimeNs time_origin_ns = 0);

  // \note real-time safe
  hal::Status poll(hal::PostureChannelReading& reading) noexcept override;

  // The scripted (noise-free) value of a channel at time_s.
  double scripted_value(std::size_t channel, double time_s) const noexcept;

 private:
  const hal::Clock& clock_;
  PostureChannelScript script_;
  std::mt19937_64 random_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  hal::TimeNs period_ns_;
  hal::TimeNs time_origin_ns_;
  hal::TimeNs next_sample_ns_ = 0;
};

}  // namespace sim
