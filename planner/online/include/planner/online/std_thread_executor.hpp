// Threads for the on-line planner in callers that are not real-time
// (grasp-tool, benches, diagnostics, tests): plain std::threads. The
// firmware uses its ThreadTableExecutor, which sets priorities and CPUs.
#pragma once

#include <system_error>
#include <thread>
#include <vector>

#include "planner/online/executor.hpp"

namespace planner::online {

class StdThreadExecutor final : public Executor {
 public:
  ~StdThreadExecutor() override { join_all(); }
  bool start(WorkerRole, std::size_t, Worker& worker) override {
    try {
      threads_.emplace_back([&worker] { worker.run(); });
      return true;
    } catch (const std::system_error&) {
      return false;
    }
  }
  void join_all() override {
    for (std::thread& thread : threads_) {
      if (thread.joinable()) {
        thread.join();
      }
    }
    threads_.clear();
  }
  // Threads started and not yet joined.
  std::size_t running() const noexcept { return threads_.size(); }

 private:
  std::vector<std::thread> threads_;
};

}  // namespace planner::online
