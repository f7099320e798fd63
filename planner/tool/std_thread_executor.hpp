// grasp-tool's threads for the on-line planner: plain std::threads (the tool
// is not real-time; the firmware's executor sets priorities and CPUs).
#pragma once

#include <thread>
#include <vector>

#include "planner/online/executor.hpp"

namespace grasp_tool {

class StdThreadExecutor final : public planner::online::Executor {
 public:
  ~StdThreadExecutor() override { join_all(); }
  bool start(planner::online::WorkerRole, std::size_t, planner::online::Worker& worker) override {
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

 private:
  std::vector<std::thread> threads_;
};

}  // namespace grasp_tool
