// Fixed-capacity FIFO of user commands shared by the CommandInput backends:
// no allocation; a full queue drops the newest and counts it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/command_input.hpp"

namespace drivers {

class CommandQueue {
 public:
  static constexpr std::size_t kCapacity = 16;

  bool push(const hal::CommandEvent& event) noexcept {
    if (size_ == kCapacity) {
      ++dropped_;
      return false;
    }
    events_[(head_ + size_) % kCapacity] = event;
    ++size_;
    return true;
  }
  bool pop(hal::CommandEvent& event) noexcept {
    if (size_ == 0) {
      return false;
    }
    event = events_[head_];
    head_ = (head_ + 1) % kCapacity;
    --size_;
    return true;
  }
  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::array<hal::CommandEvent, kCapacity> events_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace drivers
