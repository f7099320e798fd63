// A hal::CommandInput fed by the runner: "press close at t". Events are
// scheduled at configuration time (or later by the scripted user, within the
// fixed capacity) and become visible to poll() once the clock reaches them.
#pragma once

#include <cstddef>
#include <vector>

#include "hal/clock.hpp"
#include "hal/command_input.hpp"

namespace sim {

class ScriptedCommandInput final : public hal::CommandInput {
 public:
  ScriptedCommandInput(const hal::Clock& clock, std::size_t capacity = 64);

  // Schedules a command; returns false when the script is full. Events keep
  // time order (equal times: in the order scheduled). Same thread as poll().
  // \note allocation-free
  bool schedule(hal::UserCommand command, hal::TimeNs time_ns) noexcept;

  // \note real-time safe
  hal::Status poll(hal::CommandEvent& event) noexcept override;

  std::size_t pending() const noexcept { return events_.size() - next_; }

 private:
  const hal::Clock& clock_;
  std::vector<hal::CommandEvent> events_;  // capacity reserved once
  std::size_t next_ = 0;
};

}  // namespace sim
