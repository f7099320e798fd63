// Timing of fast vs Qhull epsilon on 4-contact grasps (see the header).
#include "planner/quality/quality_bench.hpp"

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "planner/quality/contact.hpp"
#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/qhull_quality.hpp"

namespace planner::quality {

namespace {

// Four rubber-like (mu 0.5) point contacts on a unit sphere, pushing inward,
// redrawn until the grasp is force-closure, so both paths do full work.
std::vector<std::vector<Wrench>> sample_grasps(int count) {
  std::mt19937 random(4);
  std::normal_distribution<double> gauss(0.0, 1.0);
  ExpandingPolytope<6> check(32);
  std::vector<std::vector<Wrench>> grasps;
  while (static_cast<int>(grasps.size()) < count) {
    std::vector<Wrench> wrenches(32);
    for (int c = 0; c < 4; ++c) {
      Contact contact;
      const Vector3 on_sphere = Vector3(gauss(random), gauss(random), gauss(random)).normalized();
      contact.position_m = on_sphere;
      contact.normal = -on_sphere;
      contact.friction = 0.5;
      contact_wrenches(contact, WrenchFrame{}, 8,
                       std::span<Wrench>(wrenches).subspan(static_cast<std::size_t>(c) * 8));
    }
    if (is_closed(check.epsilon(wrenches))) {
      grasps.push_back(std::move(wrenches));
    }
  }
  return grasps;
}

template <class Call>
double median_us_per_call(int rounds, std::size_t calls_per_round, Call&& call) {
  std::vector<double> per_call_us;
  per_call_us.reserve(static_cast<std::size_t>(rounds));
  for (int r = 0; r < rounds; ++r) {
    const auto start = std::chrono::steady_clock::now();
    call();
    const auto stop = std::chrono::steady_clock::now();
    per_call_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count() /
                          static_cast<double>(calls_per_round));
  }
  std::nth_element(per_call_us.begin(), per_call_us.begin() + rounds / 2, per_call_us.end());
  return per_call_us[static_cast<std::size_t>(rounds / 2)];
}

}  // namespace

EpsilonSpeed measure_epsilon_speed(int rounds) {
  rounds = std::max(rounds, 1);
  const std::vector<std::vector<Wrench>> grasps = sample_grasps(16);
  ExpandingPolytope<6> fast(32);
  QhullQuality qhull;
  volatile double sink = 0.0;  // keeps the calls from being optimised away
  EpsilonSpeed speed;
  speed.epsilon_fast_us_4c = median_us_per_call(rounds, grasps.size(), [&] {
    for (const auto& wrenches : grasps) {
      sink = sink + fast.epsilon(wrenches).epsilon;
    }
  });
  speed.epsilon_qhull_us_4c = median_us_per_call(rounds, grasps.size(), [&] {
    for (const auto& wrenches : grasps) {
      sink = sink + qhull.epsilon_and_volume<6>(wrenches).epsilon;
    }
  });
  speed.epsilon_speedup_vs_qhull = speed.epsilon_qhull_us_4c / speed.epsilon_fast_us_4c;
  return speed;
}

}  // namespace planner::quality
