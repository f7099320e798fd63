// hal::CanBus on Linux SocketCAN (PF_CAN, SOCK_RAW, CAN_RAW): one class for
// the real bus (can0) and the virtual one (vcan0). Non-blocking; error frames
// are enabled and folded into state() and counters().
#pragma once

#include <string>
#include <string_view>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace drivers {

class SocketCanBus final : public hal::CanBus {
 public:
  // clock: the same monotonic clock send deadlines are expressed on.
  explicit SocketCanBus(const hal::Clock& clock) noexcept;
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  // Opens and binds the interface. On failure error says what and where
  // (no AF_CAN in the kernel, no such interface, interface down).
  hal::Status open(std::string_view interface_name, std::string& error);
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }

  hal::Status send(const hal::CanFrame& frame, hal::TimeNs deadline_ns) noexcept override;
  hal::Status receive(hal::CanFrame& frame) noexcept override;
  hal::Status set_filters(std::span<const hal::CanFilter> filters) noexcept override;
  hal::CanBusState state() const noexcept override { return state_; }
  hal::CanCounters counters() const noexcept override { return counters_; }

 private:
  const hal::Clock& clock_;
  int fd_ = -1;
  hal::CanBusState state_ = hal::CanBusState::error_active;
  hal::CanCounters counters_{};
};

}  // namespace drivers
