// Timing of fast vs Qhull epsilon on 4-contact grasps (see the header).
#include "planner/quality/quality_bench.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "planner/quality/contact.hpp"
#include "planner/quality/expanding_polytope.hpp"
#include "planner/quality/qhull_quality.hpp"

namespace planner::quality {

namespace {

// Four rubber-like (mu 0.5) point contacts on a unit sphere, pushing inward
// with the normal tilted by up to 0.4 rad, redrawn until the grasp is
// force-closure, so both paths do full work. The same draws, seed and count
// as BM_EpsilonFast/4 in tests/quality/epsilon_bench.cpp (random_grasps.hpp),
// so the two figures time the same 16 grasps.
Vector3 random_unit(std::mt19937& random) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vector3 v;
  do {
    v = Vector3(gauss(random), gauss(random), gauss(random));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

std::vector<std::vector<Wrench>> sample_grasps(int count) {
  constexpr int kContacts = 4;
  constexpr double kMaxTiltRad = 0.4;
  std::mt19937 random(kContacts);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ExpandingPolytope<6> check(kContacts * 8);
  std::vector<std::vector<Wrench>> grasps;
  while (static_cast<int>(grasps.size()) < count) {
    std::vector<Wrench> wrenches(kContacts * 8);
    for (int c = 0; c < kContacts; ++c) {
      Contact contact;
      const Vector3 direction = random_unit(random);
      contact.position_m = direction;
      const Vector3 tilt = random_unit(random);
      const Vector3 normal = -direction + std::tan(kMaxTiltRad * unit(random)) *
                                              (tilt - tilt.dot(direction) * direction).normalized();
      contact.normal = normal.normalized();
      contact.friction = 0.5;
      contact.type = ContactType::point;
      contact_wrenches(contact, WrenchFrame{}, 8,
                       std::span<Wrench>(wrenches).subspan(static_cast<std::size_t>(c) * 8));
    }
    if (is_closed(check.epsilon(wrenches))) {
      grasps.push_back(std::move(wrenches));
    }
  }
  return grasps;
}

// This thread's CPU time: on a shared, loaded machine wall time measures the
// load, not the code (the Google Benchmark figures are CPU time too).
double thread_cpu_us() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e6 * static_cast<double>(now.tv_sec) + 1e-3 * static_cast<double>(now.tv_nsec);
}

template <class Call>
double median_us_per_call(int rounds, std::size_t calls_per_round, Call&& call) {
  std::vector<double> per_call_us;
  per_call_us.reserve(static_cast<std::size_t>(rounds));
  for (int r = 0; r < rounds; ++r) {
    const double start_us = thread_cpu_us();
    call();
    per_call_us.push_back((thread_cpu_us() - start_us) / static_cast<double>(calls_per_round));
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
  EpsilonSpeed speed;
  for (const auto& wrenches : grasps) {
    const QualityResult fast_result = fast.epsilon_and_volume(wrenches);
    const QualityResult fast_epsilon = fast.epsilon(wrenches);
    const QualityResult reference = qhull.epsilon_and_volume<6>(wrenches);
    const QualityResult fastest = qhull.epsilon<6>(wrenches);
    const auto relative = [](double value, double truth) {
      return std::abs(value - truth) / std::max(std::abs(truth), 1e-300);
    };
    speed.epsilon_max_relative_difference = std::max(
        {speed.epsilon_max_relative_difference, relative(fast_result.epsilon, reference.epsilon),
         relative(fast_epsilon.epsilon, reference.epsilon),
         relative(fastest.epsilon, reference.epsilon)});
    speed.volume_max_relative_difference = std::max(speed.volume_max_relative_difference,
                                                    relative(fast_result.volume, reference.volume));
  }
  volatile double sink = 0.0;  // keeps the calls from being optimised away
  speed.epsilon_fast_us_4c = median_us_per_call(rounds, grasps.size(), [&] {
    for (const auto& wrenches : grasps) {
      sink = sink + fast.epsilon(wrenches).epsilon;
    }
  });
  speed.epsilon_volume_fast_us_4c = median_us_per_call(rounds, grasps.size(), [&] {
    for (const auto& wrenches : grasps) {
      sink = sink + fast.epsilon_and_volume(wrenches).volume;
    }
  });
  speed.epsilon_qhull_us_4c = median_us_per_call(rounds, grasps.size(), [&] {
    for (const auto& wrenches : grasps) {
      sink = sink + qhull.epsilon_and_volume<6>(wrenches).volume;
    }
  });
  speed.epsilon_qhull_fastest_us_4c = median_us_per_call(rounds, grasps.size(), [&] {
    for (const auto& wrenches : grasps) {
      sink = sink + qhull.epsilon<6>(wrenches).epsilon;
    }
  });
  speed.epsilon_speedup_vs_qhull = speed.epsilon_qhull_us_4c / speed.epsilon_fast_us_4c;
  speed.epsilon_volume_speedup_vs_qhull =
      speed.epsilon_qhull_us_4c / speed.epsilon_volume_fast_us_4c;
  speed.epsilon_speedup_vs_qhull_fastest =
      speed.epsilon_qhull_fastest_us_4c / speed.epsilon_fast_us_4c;
  return speed;
}

}  // namespace planner::quality
