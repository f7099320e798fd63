// `handsim tasks` (issue 16 §3): N lockstep sessions per object of the
// paper's example set with the minimum_jerk user, and the task-completion
// figures (sim/task_completion.hpp) as a table or JSON.
#pragma once

#include <span>
#include <string_view>

#include "cli/command_line.hpp"

namespace handsim {

// The arguments after "tasks". Exit 0 after a run (whatever its figures),
// 2 for a bad command line; the figures on streams.out, one line per
// session on streams.err unless --quiet.
int run_tasks_command(std::span<const std::string_view> arguments, cli::Streams streams = {});

}  // namespace handsim
