// Scripted user commands released by simulated time.
#include "sim/scripted_command_input.hpp"

#include <algorithm>

namespace sim {

ScriptedCommandInput::ScriptedCommandInput(const hal::Clock& clock, std::size_t capacity)
    : clock_(clock) {
  events_.reserve(capacity);
}

bool ScriptedCommandInput::schedule(hal::UserCommand command, hal::TimeNs time_ns) noexcept {
  if (events_.size() == events_.capacity()) {
    // Reclaim the consumed front before giving up; keeps the capacity fixed.
    if (next_ == 0) {
      return false;
    }
    events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(next_));
    next_ = 0;
  }
  const auto later =
      std::upper_bound(events_.begin() + static_cast<std::ptrdiff_t>(next_), events_.end(), time_ns,
                       [](hal::TimeNs t, const hal::CommandEvent& e) { return t < e.time_ns; });
  events_.insert(later, hal::CommandEvent{command, time_ns});
  return true;
}

hal::Status ScriptedCommandInput::poll(hal::CommandEvent& event) noexcept {
  if (next_ >= events_.size() || events_[next_].time_ns > clock_.now_ns()) {
    return hal::Status::would_block;
  }
  event = events_[next_++];
  return hal::Status::ok;
}

}  // namespace sim
