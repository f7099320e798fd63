// The planner's threads, started from the firmware thread table (DESIGN.md
// §4): stage 1 with the planner_stage1 entry, each stage-2 tester with the
// planner_stage2_tester entry (named hand-plan2-<index>). planner/ starts no
// threads itself; this is the Executor the controller hands it.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "firmware/realtime_setup.hpp"
#include "firmware/thread_table.hpp"
#include "planner/online/executor.hpp"

namespace firmware {

class ThreadTableExecutor final : public planner::online::Executor {
 public:
  // `report` collects refused scheduling attributes (best effort) and must
  // outlive start(); start() and join_all() run on the control thread.
  ThreadTableExecutor(const ThreadTable& table, bool best_effort, RtSetupReport& report);
  ~ThreadTableExecutor() override;

  bool start(planner::online::WorkerRole role, std::size_t index,
             planner::online::Worker& worker) override;
  void join_all() override;

  std::size_t started() const noexcept { return threads_.size(); }

 private:
  const ThreadTable& table_;
  bool best_effort_;
  RtSetupReport& report_;
  std::vector<std::unique_ptr<SpecifiedThread>> threads_;
};

}  // namespace firmware
