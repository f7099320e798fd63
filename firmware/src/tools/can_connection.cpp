#include "tools/can_connection.hpp"

#include "drivers/linux/cannelloni_udp_can_bus.hpp"
#include "drivers/linux/socketcan_bus.hpp"
#include "tools/command_line.hpp"

namespace tools {
namespace {

constexpr std::string_view kCannelloniPrefix = "cannelloni:";

std::unique_ptr<hal::CanBus> open_cannelloni(std::string_view ports, std::string& error) {
  drivers::CannelloniUdpConfig config;
  const auto colon = ports.find(':');
  const auto remote = parse_unsigned("--can", ports.substr(0, colon), error);
  if (!remote || *remote == 0 || *remote > 65535) {
    error = "option '--can': '" + std::string(ports) +
            "' is not cannelloni:REMOTE_PORT[:LOCAL_PORT] with ports 1..65535";
    return nullptr;
  }
  config.remote_port = static_cast<std::uint16_t>(*remote);
  if (colon != std::string_view::npos) {
    const auto local = parse_unsigned("--can", ports.substr(colon + 1), error);
    if (!local || *local > 65535) {
      error = "option '--can': local port in '" + std::string(ports) + "' is not 0..65535";
      return nullptr;
    }
    config.local_port = static_cast<std::uint16_t>(*local);
  }
  auto bus = std::make_unique<drivers::CannelloniUdpCanBus>();
  if (bus->open(config) != hal::Status::ok) {
    error = "cannelloni bus: " + bus->error_message();
    return nullptr;
  }
  return bus;
}

}  // namespace

std::unique_ptr<hal::CanBus> open_can_bus(std::string_view spec, const hal::Clock& clock,
                                          std::string& error) {
  if (spec.starts_with(kCannelloniPrefix)) {
    return open_cannelloni(spec.substr(kCannelloniPrefix.size()), error);
  }
  auto bus = std::make_unique<drivers::SocketCanBus>(clock);
  if (bus->open(spec, error) != hal::Status::ok) {
    return nullptr;
  }
  return bus;
}

}  // namespace tools
