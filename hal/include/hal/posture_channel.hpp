// The user's posture channels (issue 16 §1): one or two continuous inputs,
// such as a myoelectric (EMG) amplitude, a trigger or a joystick axis, with
// which the user steers the finger posture (paper §5: "the final hand posture
// can be significantly influenced using only one (or few) channels").
// Backends give each channel's value normalised to the device's range:
// 0 at its minimum, 1 at its maximum. They do not clamp: a value outside
// [0, 1] (or NaN) is the device's, and the controller counts and clamps it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/status.hpp"

namespace hal {

inline constexpr std::size_t kMaxPostureChannels = 2;

struct PostureChannelReading {
  std::array<double, kMaxPostureChannels> values{};
  // Bit c set: values[c] is a fresh reading of channel c, taken at time_ns.
  std::uint32_t fresh_mask = 0;
  TimeNs time_ns = 0;
};

class PostureChannelInput {
 public:
  virtual ~PostureChannelInput() = default;

  // The channels' newest values: ok with fresh_mask saying which are fresh,
  // would_block when nothing is, closed / io_error when the device is gone.
  // Never waits.
  // \note real-time safe
  virtual Status poll(PostureChannelReading& reading) noexcept = 0;
};

}  // namespace hal
