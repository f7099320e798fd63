// In-process serial link over two SPSC byte rings; see the header.
#include "sim/serial_pipe.hpp"

namespace sim {

SerialPipe::SerialPipe(std::size_t capacity_bytes)
    : host_to_device_(capacity_bytes),
      device_to_host_(capacity_bytes),
      host_(device_to_host_, host_to_device_),
      device_(host_to_device_, device_to_host_) {
  host_.peer_ = &device_;
  device_.peer_ = &host_;
}

hal::Status SerialPipeEnd::configure(const hal::SerialConfig& config) noexcept {
  if (config.data_bits < 5 || config.data_bits > 8 || config.stop_bits < 1 ||
      config.stop_bits > 2 || config.baud == 0) {
    return hal::Status::invalid_argument;
  }
  config_ = config;
  return hal::Status::ok;
}

hal::Status SerialPipeEnd::read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept {
  bytes_read = buffer.empty() ? 0 : incoming_.pop(buffer.data(), buffer.size());
  return bytes_read == 0 ? hal::Status::would_block : hal::Status::ok;
}

hal::Status SerialPipeEnd::write(std::span<const std::uint8_t> bytes,
                                 std::size_t& bytes_written) noexcept {
  bytes_written = bytes.empty() ? 0 : outgoing_.push(bytes.data(), bytes.size());
  if (bytes_written < bytes.size()) {
    bytes_refused_.fetch_add(bytes.size() - bytes_written, std::memory_order_relaxed);
  }
  return bytes_written == 0 && !bytes.empty() ? hal::Status::would_block : hal::Status::ok;
}

hal::Status SerialPipeEnd::flush() noexcept {
  // Drained by popping, which is the consumer's right; reset() is not thread-safe.
  incoming_.consume_all([](std::uint8_t) {});
  return hal::Status::ok;
}

hal::Status SerialPipeEnd::set_modem_lines(bool rts, bool dtr) noexcept {
  rts_.store(rts, std::memory_order_release);
  dtr_.store(dtr, std::memory_order_release);
  return hal::Status::ok;
}

bool SerialPipeEnd::peer_rts() const noexcept {
  return peer_->rts_.load(std::memory_order_acquire);
}

bool SerialPipeEnd::peer_dtr() const noexcept {
  return peer_->dtr_.load(std::memory_order_acquire);
}

}  // namespace sim
