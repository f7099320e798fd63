// The wrong-baud UART model; see uart_misread.hpp.
#include "sim/uart_misread.hpp"

#include <cmath>

namespace sim {

namespace {

constexpr int kBitsPerFrame = 10;  // start, 8 data, stop

// The line level during sender bit n (idle, 1, outside the frames).
int line_bit(std::span<const std::uint8_t> sent, long long n) noexcept {
  if (n < 0 || n >= static_cast<long long>(sent.size()) * kBitsPerFrame) {
    return 1;
  }
  const auto byte = static_cast<std::size_t>(n / kBitsPerFrame);
  const int bit = static_cast<int>(n % kBitsPerFrame);
  if (bit == 0) {
    return 0;
  }
  if (bit == kBitsPerFrame - 1) {
    return 1;
  }
  return (sent[byte] >> (bit - 1)) & 1;
}

// The level at time t (in sender bit times).
int line_at(std::span<const std::uint8_t> sent, double t) noexcept {
  return line_bit(sent, static_cast<long long>(std::floor(t)));
}

}  // namespace

std::size_t uart_misread(std::span<const std::uint8_t> sent, double ratio,
                         std::span<std::uint8_t> out) noexcept {
  if (!(ratio > 0.0) || !std::isfinite(ratio)) {
    return 0;
  }
  const double bit_s = 1.0 / ratio;  // the receiver's bit time, in sender bits
  const long long end = static_cast<long long>(sent.size()) * kBitsPerFrame;
  std::size_t received = 0;
  double t = 0.0;  // the receiver looks for a start edge from here
  while (received < out.size()) {
    // Next falling edge at or after t: edges sit on sender bit boundaries.
    long long edge = static_cast<long long>(std::ceil(t));
    while (edge <= end && !(line_bit(sent, edge - 1) == 1 && line_bit(sent, edge) == 0)) {
      ++edge;
    }
    if (edge > end) {
      break;
    }
    const double start = static_cast<double>(edge);
    if (line_at(sent, start + 0.5 * bit_s) != 0) {
      t = start + 0.5 * bit_s;  // a glitch, not a start bit
      continue;
    }
    std::uint8_t byte = 0;
    for (int bit = 0; bit < 8; ++bit) {
      byte = static_cast<std::uint8_t>(byte | (line_at(sent, start + (bit + 1.5) * bit_s) << bit));
    }
    const bool framing_error = line_at(sent, start + 9.5 * bit_s) == 0;
    out[received++] = framing_error ? std::uint8_t{0} : byte;
    t = start + 9.5 * bit_s;
  }
  return received;
}

}  // namespace sim
