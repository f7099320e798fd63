// `handctl run --config FILE.yaml [--best-effort] [--report FILE.json]
// [--duration-s S]`: the real controller, wired to the Linux drivers (the
// hardware composition root): the on-line planner built from the
// configuration, SocketCAN (or cannelloni:REMOTE[:LOCAL] over loopback UDP),
// the Flock of Birds on termios, the evdev button, and a ControllerSession.
#pragma once

#include <span>
#include <string_view>

#include "firmware/periodic_driver.hpp"

namespace firmware {

// Returns the process exit code: 0 after a normal stop, 1 when a device or the
// real-time set-up failed, 2 for a bad command line or configuration.
// thread_allocations: the executable's interposed malloc counter, used with
// --count-allocations (nullptr: the option is refused).
int handctl_run(std::span<const std::string_view> arguments,
                ThreadAllocationCounter thread_allocations = nullptr);

}  // namespace firmware
