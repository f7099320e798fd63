#include "tools/can_connection.hpp"

#include <charconv>
#include <cstdint>
#include <optional>

#include "drivers/linux/cannelloni_udp_can_bus.hpp"
#include "drivers/linux/socketcan_bus.hpp"

namespace tools {
namespace {

constexpr std::string_view kCannelloniPrefix = "cannelloni:";

// A port number: decimal digits only, 0..65535.
std::optional<std::uint16_t> port_number(std::string_view text) {
  std::uint16_t port = 0;
  const auto [end, result] = std::from_chars(text.data(), text.data() + text.size(), port);
  if (text.empty() || result != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return port;
}

std::unique_ptr<hal::CanBus> open_cannelloni(std::string_view ports, std::string& error) {
  drivers::CannelloniUdpConfig config;
  const auto colon = ports.find(':');
  const auto remote = port_number(ports.substr(0, colon));
  if (!remote || *remote == 0) {
    error = "option '--can': '" + std::string(ports) +
            "' is not cannelloni:REMOTE_PORT[:LOCAL_PORT] with ports 1..65535";
    return nullptr;
  }
  config.remote_port = *remote;
  if (colon != std::string_view::npos) {
    const auto local = port_number(ports.substr(colon + 1));
    if (!local) {
      error = "option '--can': local port in '" + std::string(ports) + "' is not 0..65535";
      return nullptr;
    }
    config.local_port = *local;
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
