// handctl can-probe and handctl hand on the real bus: the POSIX clock and the
// bus --can names (SocketCAN, or cannelloni over UDP); the tools' logic is in
// the firmware library (firmware/can_bringup_tools.hpp).
#include <memory>
#include <string>

#include "drivers/linux/posix_clock.hpp"
#include "firmware/can_bringup_tools.hpp"
#include "tools/can_connection.hpp"
#include "tools/tools.hpp"

namespace tools {
namespace {

using CanTool = int (*)(std::span<const std::string_view>, hal::Clock&,
                        const firmware::CanBusOpener&, firmware::ToolOutput);

int run_on_real_bus(CanTool tool, std::span<const std::string_view> arguments) {
  drivers::PosixClock clock;
  std::unique_ptr<hal::CanBus> bus;
  const firmware::CanBusOpener open_bus = [&clock, &bus](std::string_view spec,
                                                         std::string& error) {
    bus = open_can_bus(spec, clock, error);
    return bus.get();
  };
  return tool(arguments, clock, open_bus, {});
}

}  // namespace

int can_probe(std::span<const std::string_view> arguments) {
  return run_on_real_bus(firmware::can_probe_tool, arguments);
}

int hand_command(std::span<const std::string_view> arguments) {
  return run_on_real_bus(firmware::hand_tool, arguments);
}

}  // namespace tools
