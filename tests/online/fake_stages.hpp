// Fake stage-1 and stage-2 pieces for the on-line planner's tests: a seeded
// candidate generator that scatters pre-grasps around the target pose, and
// testers whose verdict is a fixed function of the candidate, so results are
// checkable and reproducible. Plus a hand-driven clock, a steady clock and a
// std::thread executor.
#pragma once

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "planner/core/monotonic_clock.hpp"
#include "planner/online/bench_support.hpp"
#include "planner/online/executor.hpp"
#include "planner/online/stage_interfaces.hpp"
#include "planner/online/std_thread_executor.hpp"
#include "planner/search/random.hpp"

namespace online_test {

using planner::Pose;
using planner::Vector3;
using planner::online::CandidateOutbox;
using planner::online::CandidatePreGrasp;
using planner::online::TestedGrasp;

// The wrist 15 cm below the object, x_m along x, hand axes as the object's.
inline Pose wrist_at(double x_m) {
  Pose X_ObjectWrist = Pose::Identity();
  X_ObjectWrist.translation() = Vector3(x_m, 0.0, -0.15);
  return X_ObjectWrist;
}

// Waits (bounded, polling every ms) until `done()` holds; false on time-out.
template <typename Predicate>
bool wait_until(Predicate done, std::chrono::milliseconds limit = std::chrono::milliseconds(5000)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// SplitMix64: tiny, seeded, identical on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() { return planner::search::splitmix64_next(state_); }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

// Every `steps_per_candidate` steps emits a candidate within +-20 mm of the
// current target, with a random energy.
class FakeSearch final : public planner::online::PreGraspSearch {
 public:
  explicit FakeSearch(std::uint64_t seed, std::size_t steps_per_candidate = 10)
      : random_(seed), steps_per_candidate_(steps_per_candidate) {}

  void retarget(const Pose& X_ObjectHand) noexcept override {
    target_ = X_ObjectHand;
    retargets_.fetch_add(1);
  }
  void restart() noexcept override { restarts_.fetch_add(1); }

  std::size_t search(std::size_t max_steps, CandidateOutbox& outbox) noexcept override {
    for (std::size_t i = 0; i < max_steps; ++i) {
      ++steps_;
      if (steps_ % steps_per_candidate_ != 0) {
        continue;
      }
      CandidatePreGrasp candidate;
      Pose X_ObjectHand = target_;
      X_ObjectHand.translation() +=
          Vector3(0.04 * (random_.uniform() - 0.5), 0.04 * (random_.uniform() - 0.5), 0.0);
      candidate.set_X_ObjectHand(X_ObjectHand);
      candidate.dof_count = 4;
      for (std::size_t d = 0; d < 4; ++d) {
        candidate.dofs_rad[d] = random_.uniform();
      }
      candidate.energy = -random_.uniform();
      candidate.id = ++next_id_;
      outbox.push(candidate);
    }
    return max_steps;
  }

  std::uint64_t retargets() const { return retargets_.load(); }
  std::uint64_t restarts() const { return restarts_.load(); }
  const Pose& target() const { return target_; }

 private:
  SplitMix64 random_;
  std::size_t steps_per_candidate_;
  std::uint64_t steps_ = 0;
  std::uint64_t next_id_ = 0;
  Pose target_ = Pose::Identity();
  std::atomic<std::uint64_t> retargets_{0};
  std::atomic<std::uint64_t> restarts_{0};
};

// Accepts one candidate in `accept_every` (by id); epsilon from the energy.
// Optionally burns `work_iterations` of arithmetic per test to make load.
class FakeTester final : public planner::online::GraspTester {
 public:
  explicit FakeTester(std::uint64_t accept_every = 2, std::uint64_t work_iterations = 0)
      : accept_every_(accept_every), work_iterations_(work_iterations) {}

  bool test(const CandidatePreGrasp& candidate, TestedGrasp& result) noexcept override {
    volatile double sink = 0.0;
    for (std::uint64_t i = 0; i < work_iterations_; ++i) {
      sink = sink + std::sqrt(static_cast<double>(i));
    }
    tested_.fetch_add(1);
    result.solution.X_ObjectHand = candidate.X_ObjectHand_row_major;
    result.solution.dof_count = candidate.dof_count;
    result.solution.pregrasp_dofs_rad = candidate.dofs_rad;
    result.solution.closed_dofs_rad = candidate.dofs_rad;
    result.solution.epsilon = -0.5 * candidate.energy;
    result.solution.volume = 0.01;
    result.force_closure = candidate.id % accept_every_ == 0;
    return result.force_closure;
  }

  std::uint64_t tested() const { return tested_.load(); }

  // The hold check: a grasp holds when fake_holds(its epsilon), which
  // drops about half of them (checkable from a snapshot's epsilons).
  static bool fake_holds(double epsilon) { return std::fmod(epsilon * 1e3, 2.0) >= 1.0; }
  bool check_hold(TestedGrasp& grasp) noexcept override {
    hold_checks_.fetch_add(1);
    grasp.hold_checked = true;
    grasp.held = fake_holds(grasp.solution.epsilon);
    return grasp.held;
  }
  std::uint64_t hold_checks() const { return hold_checks_.load(); }

 private:
  std::uint64_t accept_every_;
  std::uint64_t work_iterations_;
  std::atomic<std::uint64_t> tested_{0};
  std::atomic<std::uint64_t> hold_checks_{0};
};

// Blocks inside test() until released: a tester stuck on a hard closing.
class BlockingTester final : public planner::online::GraspTester {
 public:
  bool test(const CandidatePreGrasp&, TestedGrasp&) noexcept override {
    entered_.fetch_add(1);
    while (!released_.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }
  void release() { released_.store(true); }
  std::uint64_t entered() const { return entered_.load(); }

 private:
  std::atomic<bool> released_{false};
  std::atomic<std::uint64_t> entered_{0};
};

class ManualClock final : public planner::MonotonicClock {
 public:
  std::int64_t now_ns() const noexcept override { return now_ns_.load(); }
  void advance_ns(std::int64_t step_ns) { now_ns_.fetch_add(step_ns); }

 private:
  std::atomic<std::int64_t> now_ns_{1'000'000'000};
};

using SteadyClock = planner::online::SteadyMonotonicClock;
using ThreadExecutor = planner::online::StdThreadExecutor;

}  // namespace online_test
