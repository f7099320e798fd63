// A latest-value box: one writer thread publishes values of a trivially
// copyable T, one reader thread takes the newest one. Used between the RT loop
// and the planner (wrist pose one way, solution snapshots the other), so
// neither side ever waits for the other (DESIGN.md §2).
//
// Hand-written triple buffer rather than a library type: Boost.Lockfree has
// queues but no overwrite-newest box, and realtime_tools' box takes a mutex.
// Both sides are wait-free (one atomic exchange each, no retry loop), values
// are never torn, and older values are simply overwritten.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace planner {

template <typename T>
class LatestValueBox {
  static_assert(std::is_trivially_copyable_v<T>, "LatestValueBox holds trivially copyable values");

 public:
  LatestValueBox() noexcept = default;
  LatestValueBox(const LatestValueBox&) = delete;
  LatestValueBox& operator=(const LatestValueBox&) = delete;

  // Writer thread only. The slot the next publish() will hand over; fill it in
  // place to avoid copying large values. Its previous content is stale.
  // \note real-time safe, wait-free
  T& writer_slot() noexcept { return slots_[back_].value; }

  // Writer thread only. Makes the writer slot the newest value.
  // \note real-time safe, wait-free
  void publish() noexcept {
    const std::uint8_t previous =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFreshBit), std::memory_order_acq_rel);
    back_ = static_cast<std::uint8_t>(previous & kIndexMask);
  }

  // Writer thread only. Copies value into the writer slot and publishes it.
  // \note real-time safe, wait-free
  void write(const T& value) noexcept {
    writer_slot() = value;
    publish();
  }

  // Reader thread only. The newest published value, or nullptr before the
  // first publish. The pointee stays valid and unchanged until the reader's
  // next call to read().
  // \note real-time safe, wait-free
  const T* read() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFreshBit) != 0) {
      const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
      front_ = static_cast<std::uint8_t>(previous & kIndexMask);
      has_value_ = true;
    }
    return has_value_ ? &slots_[front_].value : nullptr;
  }

  // Reader thread only: whether a value newer than the last read() is waiting.
  // A guess from any other thread.
  // \note real-time safe, wait-free
  bool has_new() const noexcept {
    return (middle_.load(std::memory_order_acquire) & kFreshBit) != 0;
  }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFreshBit = 0x4;

  // Each slot on its own cache line so writer and reader do not false-share.
  struct alignas(64) Slot {
    T value{};
  };

  std::array<Slot, 3> slots_{};
  // Index of the slot in the middle plus kFreshBit when it holds a value the
  // reader has not taken yet. The only variable both threads touch.
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  alignas(64) std::uint8_t back_ = 0;   // writer's slot
  alignas(64) std::uint8_t front_ = 2;  // reader's slot
  bool has_value_ = false;              // reader-side
};

}  // namespace planner
