// `handctl run --config FILE.yaml [--best-effort] [--report FILE.json]
// [--duration-s S]`: the real controller, wired to the Linux drivers (the
// hardware composition root). The planner is not in this build yet: the loop
// runs without solutions (approach posture) and says so.
#pragma once

#include <span>
#include <string_view>

namespace firmware {

// Returns the process exit code: 0 after a normal stop, 1 when a device or the
// real-time set-up failed, 2 for a bad command line or configuration.
int handctl_run(std::span<const std::string_view> arguments);

}  // namespace firmware
