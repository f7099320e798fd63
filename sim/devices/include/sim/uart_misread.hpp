// What a UART set to the wrong baud rate makes of a byte stream: the fault
// "tracker baud mismatch" of the simulator. The bytes go out back to back as
// 8N1 frames (start bit 0, eight data bits LSB first, stop bit 1); the
// receiver, running at ratio times the sender's baud rate, starts a frame at
// each falling edge, samples the middle of its own bit times, and delivers
// 0x00 for a frame whose stop bit reads 0 (a framing error, as Linux does
// without IGNPAR or PARMRK). Pure computation, allocation-free.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace sim {

// The bytes received, written to out (at most out.size(); the rest is cut).
std::size_t uart_misread(std::span<const std::uint8_t> sent, double ratio,
                         std::span<std::uint8_t> out) noexcept;

}  // namespace sim
