// The human reach's draws and sub-movements (sim/human_reach.hpp).
#include "sim/human_reach.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "sim/scenario_loader.hpp"

namespace {

const planner::Vector3 kUp = planner::Vector3::UnitZ();
auto any_start = [](const sim::HumanReach::Start&) { return true; };

TEST(HumanReach, StartsAreAboveTheTableWithinTheDistanceRange) {
  sim::HumanReachBehaviour behaviour;
  sim::HumanReach reach(behaviour, kUp, 7);
  for (int draw = 0; draw < 200; ++draw) {
    const sim::HumanReach::Start start = reach.draw_start(nullptr, any_start);
    EXPECT_NEAR(start.from_Object.norm(), 1.0, 1e-12);
    EXPECT_GE(std::asin(start.from_Object.dot(kUp)), behaviour.min_elevation_rad - 1e-12);
    EXPECT_GE(start.distance_m, behaviour.start_distance_min_m);
    EXPECT_LE(start.distance_m, behaviour.start_distance_max_m);
  }
}

TEST(HumanReach, ARetryComesFromANewDirection) {
  sim::HumanReach reach(sim::HumanReachBehaviour{}, kUp, 3);
  sim::HumanReach::Start start = reach.draw_start(nullptr, any_start);
  for (int draw = 0; draw < 100; ++draw) {
    const sim::HumanReach::Start next = reach.draw_start(&start.from_Object, any_start);
    EXPECT_GE(std::acos(std::clamp(next.from_Object.dot(start.from_Object), -1.0, 1.0)), 0.5);
    start = next;
  }
}

TEST(HumanReach, RefusedStartsAreDrawnAgain) {
  sim::HumanReach reach(sim::HumanReachBehaviour{}, kUp, 5);
  for (int draw = 0; draw < 50; ++draw) {
    const sim::HumanReach::Start start = reach.draw_start(
        nullptr, [](const sim::HumanReach::Start& s) { return s.from_Object.x() > 0.0; });
    EXPECT_GT(start.from_Object.x(), 0.0);
  }
}

TEST(HumanReach, TheSameSeedDrawsTheSameStartsAndNoise) {
  sim::HumanReach a(sim::HumanReachBehaviour{}, kUp, 11);
  sim::HumanReach b(sim::HumanReachBehaviour{}, kUp, 11);
  sim::HumanReach c(sim::HumanReachBehaviour{}, kUp, 12);
  const auto sa = a.draw_start(nullptr, any_start);
  const auto sb = b.draw_start(nullptr, any_start);
  const auto sc = c.draw_start(nullptr, any_start);
  EXPECT_EQ(sa.from_Object, sb.from_Object);
  EXPECT_EQ(sa.distance_m, sb.distance_m);
  EXPECT_NE(sa.from_Object, sc.from_Object);
}

TEST(HumanReach, ANoisyMoveMissesItsAimByAboutTheEndpointNoise) {
  sim::HumanReachBehaviour behaviour;
  sim::HumanReach reach(behaviour, kUp, 1);
  planner::Pose start = planner::Pose::Identity();
  start.translation() = planner::Vector3(0.4, 0.0, 0.0);
  planner::Pose aim = planner::Pose::Identity();
  double sum_squared_miss_m2 = 0.0;
  constexpr int kMoves = 400;
  double now_s = 0.0;
  for (int move = 0; move < kMoves; ++move) {
    reach.rest_at(start, now_s);
    reach.move_to(aim, now_s);
    now_s = reach.move_end_s();
    const planner::Vector3 miss = reach.motion(now_s).X.translation() - aim.translation();
    sum_squared_miss_m2 += miss.squaredNorm();
    now_s += 1.0;
  }
  // Three axes of sd 5 % of 0.4 m: an rms 3-D miss of sqrt(3) * 20 mm.
  const double rms_miss_m = std::sqrt(sum_squared_miss_m2 / kMoves);
  EXPECT_NEAR(rms_miss_m, std::sqrt(3.0) * behaviour.endpoint_noise * 0.4, 0.004);
  EXPECT_EQ(reach.aim().translation(), aim.translation());  // the aim, not the noisy end
}

TEST(HumanReach, AMoveLastsAsFittsLawSays) {
  sim::HumanReachBehaviour behaviour;
  sim::HumanReach reach(behaviour, kUp, 1);
  planner::Pose start = planner::Pose::Identity();
  start.translation() = planner::Vector3(0.4, 0.0, 0.0);
  reach.rest_at(start, 10.0);
  reach.move_to(planner::Pose::Identity(), 10.0, /*noisy=*/false);
  const double expected_s =
      behaviour.fitts_intercept_s +
      behaviour.fitts_slope_s * std::log2(1.0 + 0.4 / behaviour.fitts_width_m);
  EXPECT_NEAR(reach.move_end_s() - 10.0, expected_s, 1e-9);
  EXPECT_TRUE(reach.moving(10.0 + expected_s / 2));
  EXPECT_FALSE(reach.moving(10.0 + expected_s + 1e-6));
  EXPECT_LT(reach.motion(10.0 + expected_s).X.translation().norm(), 1e-12);  // noise off: exact
}

}  // namespace

namespace {

TEST(HumanUserScenario, ReachAndHumanKeysAreReadFromTheScenarioFile) {
  const sim::Scenario scenario = sim::parse_scenario(
      "user: {reach: minimum_jerk, human: {start_distance_m: [0.35, 0.45], max_attempts: 3,\n"
      "       retry_on_slip: false, close_timeout_s: 4}}\n",
      "human.yaml");
  EXPECT_EQ(scenario.user.reach, sim::ReachStyle::minimum_jerk);
  EXPECT_DOUBLE_EQ(scenario.user.human.start_distance_min_m, 0.35);
  EXPECT_DOUBLE_EQ(scenario.user.human.start_distance_max_m, 0.45);
  EXPECT_EQ(scenario.user.human.max_attempts, 3U);
  EXPECT_FALSE(scenario.user.human.retry_on_slip);
  EXPECT_DOUBLE_EQ(scenario.user.human.close_timeout_s, 4.0);
  EXPECT_EQ(sim::parse_scenario("name: x\n", "plain.yaml").user.reach, sim::ReachStyle::steady);
}

TEST(HumanUserScenario, BadReachKeysAreNamedWithTheirLine) {
  const auto message = [](const char* text) {
    try {
      (void)sim::parse_scenario(text, "bad.yaml");
    } catch (const sim::ScenarioError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("user:\n  reach: fast\n").find("bad.yaml:2: key 'user.reach'"),
            std::string::npos);
  EXPECT_NE(message("user: {human: {start_distance_m: [0.5, 0.3]}}\n").find("start_distance_m"),
            std::string::npos);
  EXPECT_NE(message("user: {human: {wobble: 1}}\n").find("unknown key"), std::string::npos);
}

}  // namespace
