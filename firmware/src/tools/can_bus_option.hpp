// The --can option of the CAN bring-up tools (can-probe, hand): what
// tools/can_connection.hpp opens.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace firmware {

inline CLI::Option* add_can_bus_option(CLI::App& app, std::string& can) {
  return app
      .add_option("--can", can,
                  "the hand's CAN bus: a SocketCAN interface\n"
                  "(can0, vcan0) or cannelloni v2 over loopback UDP")
      ->required()
      ->type_name("IFACE|cannelloni:REMOTE_PORT[:LOCAL_PORT]");
}

}  // namespace firmware
