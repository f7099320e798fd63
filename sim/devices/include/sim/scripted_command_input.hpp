// A hal::CommandInput fed by the runner: "press close at t". Events are
// scheduled at configuration time (or later by the scripted user, within the
// fixed capacity) and become visible to poll() once the clock reaches them.
//
// Threads: schedule() may run on one thread (the scripted user's) and poll()
// on another (the RT loop's, in realtime sessions): scheduled events pass
// through a lock-free single-producer/single-consumer queue and are sorted
// into time order on the poll thread. Both allocate nothing.
#pragma once

#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <vector>

#include "hal/clock.hpp"
#include "hal/command_input.hpp"

namespace sim {

class ScriptedCommandInput final : public hal::CommandInput {
 public:
  ScriptedCommandInput(const hal::Clock& clock, std::size_t capacity = 64);

  // Schedules a command; returns false when the script is full. Events keep
  // time order (equal times: in the order scheduled). One producer thread.
  // \note allocation-free, wait-free
  bool schedule(hal::UserCommand command, hal::TimeNs time_ns) noexcept;

  // \note real-time safe
  hal::Status poll(hal::CommandEvent& event) noexcept override;

  // Events not yet polled. Poll thread (or any thread while nobody polls).
  std::size_t pending() const noexcept;

 private:
  // Poll thread: moves what schedule() queued into the sorted script.
  void take_scheduled() noexcept;

  const hal::Clock& clock_;
  boost::lockfree::spsc_queue<hal::CommandEvent> scheduled_;
  std::vector<hal::CommandEvent> events_;  // capacity reserved once
  std::size_t next_ = 0;
};

}  // namespace sim
