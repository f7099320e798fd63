// Scripted user commands released by the session's clock.
#include "sim/scripted_command_input.hpp"

#include <algorithm>

namespace sim {

ScriptedCommandInput::ScriptedCommandInput(const hal::Clock& clock, std::size_t capacity)
    : clock_(clock), scheduled_(capacity) {
  events_.reserve(capacity);
}

bool ScriptedCommandInput::schedule(hal::UserCommand command, hal::TimeNs time_ns) noexcept {
  return scheduled_.push(hal::CommandEvent{command, time_ns});
}

void ScriptedCommandInput::take_scheduled() noexcept {
  hal::CommandEvent event{};
  while (scheduled_.read_available() > 0) {
    if (events_.size() == events_.capacity()) {
      // Reclaim the consumed front before giving up; keeps the capacity fixed.
      if (next_ == 0) {
        return;  // full: the rest waits in the queue
      }
      events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(next_));
      next_ = 0;
    }
    scheduled_.pop(event);
    const auto later = std::upper_bound(
        events_.begin() + static_cast<std::ptrdiff_t>(next_), events_.end(), event.time_ns,
        [](hal::TimeNs t, const hal::CommandEvent& e) { return t < e.time_ns; });
    events_.insert(later, event);
  }
}

hal::Status ScriptedCommandInput::poll(hal::CommandEvent& event) noexcept {
  take_scheduled();
  if (next_ >= events_.size() || events_[next_].time_ns > clock_.now_ns()) {
    return hal::Status::would_block;
  }
  event = events_[next_++];
  return hal::Status::ok;
}

std::size_t ScriptedCommandInput::pending() const noexcept {
  return events_.size() - next_ + scheduled_.read_available();
}

}  // namespace sim
