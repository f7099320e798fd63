// How the on-line planner gets threads: planner/ starts none of its own
// (DESIGN.md §3). The caller implements Executor (the firmware from its thread
// table with RT priorities and pinning, the tool with std::thread) and the
// planner hands it one Worker per thread.
#pragma once

#include <cstddef>

namespace planner::online {

enum class WorkerRole {
  kStage1Search,  // annealing + solution management (one)
  kStage2Tester,  // closing checks (index 0..N-1)
};

class Worker {
 public:
  virtual ~Worker() = default;
  // Runs until the planner asks it to stop; returns then.
  virtual void run() noexcept = 0;
};

class Executor {
 public:
  virtual ~Executor() = default;
  // Starts `worker.run()` on a new thread. `worker` outlives the thread.
  // Returns false if no thread could be started.
  virtual bool start(WorkerRole role, std::size_t index, Worker& worker) = 0;
  // Waits for every started thread to return from run().
  virtual void join_all() = 0;
};

}  // namespace planner::online
