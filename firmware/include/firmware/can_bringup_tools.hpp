// The CAN bring-up tools `handctl can-probe` and `handctl hand`, apart from
// the bus and clock they run on: handctl hands them SocketCAN (or cannelloni)
// and the POSIX clock; tests hand them the puck emulator on a simulated bus
// and a lockstep clock, so the tools' whole logic runs without kernel CAN.
#pragma once

#include <cstdio>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace firmware {

// Opens the bus named by --can, or returns nullptr with error set (naming the
// interface and the problem). The opener owns the bus; it outlives the call.
using CanBusOpener = std::function<hal::CanBus*(std::string_view spec, std::string& error)>;

struct ToolOutput {
  std::FILE* out = stdout;  // the tool's report
  std::FILE* err = stderr;  // usage, errors, progress
};

// `can-probe --can IFACE [--verbose]` and `hand --can IFACE ACTION` with the
// arguments after the subcommand's name. Return the process exit code: 0 ok,
// 1 when the bus, the hand or a command failed, 2 for a bad command line
// (the message names the option or argument). The bus is opened only after
// the command line is valid.
int can_probe_tool(std::span<const std::string_view> arguments, hal::Clock& clock,
                   const CanBusOpener& open_bus, ToolOutput output = {});
int hand_tool(std::span<const std::string_view> arguments, hal::Clock& clock,
              const CanBusOpener& open_bus, ToolOutput output = {});

}  // namespace firmware
