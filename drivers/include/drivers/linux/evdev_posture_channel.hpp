// hal::PostureChannelInput from absolute axes (EV_ABS) of a Linux input
// device: any joystick, trigger, slider or EMG adapter that shows up as one.
// Each channel is one axis code (ABS_X, ABS_Z, ABS_GAS, ...), normalised
// by the range the kernel reports for it (EVIOCGABS at open).
//
// Freshness: an evdev axis sends an event only when its value changes, and
// its last value stands until then. So while the device is there (its reads
// end in EAGAIN, not ENODEV), every poll reports every channel whose value
// is known as fresh; an unplugged device makes poll() return closed, and the
// controller's staleness timer then declares the channels dead.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "drivers/linux/evdev_event_reader.hpp"
#include "hal/clock.hpp"
#include "hal/posture_channel.hpp"

namespace drivers {

struct EvdevAxis {
  std::uint16_t code = 0;  // linux/input-event-codes.h ABS_*
  std::int32_t minimum = 0;
  std::int32_t maximum = 0;
};

struct EvdevAxisCounters {
  std::uint64_t axis_events = 0;   // EV_ABS events of a configured axis
  std::uint64_t other_events = 0;  // everything else (other axes, keys, sync)
  std::uint64_t short_reads = 0;
};

class EvdevPostureChannel final : public hal::PostureChannelInput {
 public:
  // axes: one per channel (at most hal::kMaxPostureChannels are used).
  EvdevPostureChannel(const hal::Clock& clock, std::span<const EvdevAxis> axes) noexcept;
  EvdevPostureChannel(const EvdevPostureChannel&) = delete;
  EvdevPostureChannel& operator=(const EvdevPostureChannel&) = delete;

  // Opens the device, reads each axis's range and present value
  // (EVIOCGABS); an axis the device does not have is an error naming it.
  hal::Status open(std::string_view device_path, std::string& error);
  // Takes over an already open descriptor with the ranges given at
  // construction and no value known yet (tests use a pipe).
  void adopt_fd(int fd) noexcept;

  hal::Status poll(hal::PostureChannelReading& reading) noexcept override;
  EvdevAxisCounters counters() const noexcept {
    EvdevAxisCounters counters = counters_;
    counters.short_reads = reader_.short_reads();
    return counters;
  }

 private:
  void apply(std::uint16_t code, std::int32_t value) noexcept;

  const hal::Clock& clock_;
  std::array<EvdevAxis, hal::kMaxPostureChannels> axes_{};
  std::size_t axis_count_ = 0;
  std::array<std::int32_t, hal::kMaxPostureChannels> raw_{};
  std::uint32_t known_mask_ = 0;
  EvdevEventReader reader_;
  EvdevAxisCounters counters_{};
};

}  // namespace drivers
