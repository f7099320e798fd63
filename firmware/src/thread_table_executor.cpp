// Planner threads from the thread table.
#include "firmware/thread_table_executor.hpp"

#include <string>

namespace firmware {

ThreadTableExecutor::ThreadTableExecutor(const ThreadTable& table, bool best_effort,
                                         RtSetupReport& report)
    : table_(table), best_effort_(best_effort), report_(report) {}

ThreadTableExecutor::~ThreadTableExecutor() {
  join_all();
}

bool ThreadTableExecutor::start(planner::online::WorkerRole role, std::size_t index,
                                planner::online::Worker& worker) {
  const bool is_tester = role == planner::online::WorkerRole::kStage2Tester;
  ThreadSpec spec = thread_spec(
      table_, is_tester ? ThreadRole::planner_stage2_tester : ThreadRole::planner_stage1);
  // SpecifiedThread copies the name before start() returns.
  const std::string name =
      is_tester ? std::string(spec.name) + "-" + std::to_string(index) : std::string(spec.name);
  spec.name = name;
  auto thread = std::make_unique<SpecifiedThread>();
  if (!thread->start(
          spec, best_effort_, [&worker] { worker.run(); }, report_)) {
    return false;
  }
  threads_.push_back(std::move(thread));
  return true;
}

void ThreadTableExecutor::join_all() {
  for (const auto& thread : threads_) {
    thread->join();
  }
  threads_.clear();
}

}  // namespace firmware
