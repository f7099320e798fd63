// The annealing schedule reproduces the reference's temperatures and the
// Ingber jump stays inside (-1, 1) and narrows as it cools.
#include "planner/search/annealing_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/search/random.hpp"

namespace planner::search {
namespace {

TEST(AnnealingSchedule, OnlineTemperaturesMatchTheReferenceTable) {
  const AnnealingParameters online = AnnealingParameters::online();
  EXPECT_NEAR(neighbour_temperature(online, 100), 0.91, 0.01);
  EXPECT_NEAR(acceptance_temperature(online, 100), 0.82, 0.01);
  EXPECT_NEAR(neighbour_temperature(online, 1000), 5.1e-3, 0.1e-3);
  EXPECT_NEAR(acceptance_temperature(online, 1000), 4.5e-2, 0.1e-2);
  EXPECT_NEAR(neighbour_temperature(online, 2000), 2.2e-4, 0.1e-4);
  EXPECT_NEAR(acceptance_temperature(online, 2000), 1.1e-2, 0.1e-2);
}

TEST(AnnealingSchedule, DefaultSetMatchesTheReferenceTable) {
  const AnnealingParameters reference = AnnealingParameters::reference_default();
  EXPECT_NEAR(neighbour_temperature(reference, 30000) / 9.4e-6, 1.0, 0.02);
  EXPECT_NEAR(acceptance_temperature(reference, 70000) / 5.5e-7, 1.0, 0.02);
}

TEST(AnnealingSchedule, NeighbourAdjustScalesOnlyTheNeighbourTemperature) {
  AnnealingParameters adjusted = AnnealingParameters::online();
  adjusted.neighbour_adjust = 0.5;
  const AnnealingParameters online = AnnealingParameters::online();
  EXPECT_DOUBLE_EQ(neighbour_temperature(adjusted, 500), 0.5 * neighbour_temperature(online, 500));
  EXPECT_DOUBLE_EQ(acceptance_temperature(adjusted, 500), acceptance_temperature(online, 500));
}

TEST(IngberJump, StaysInsideTheUnitIntervalAndIsOddAboutTheMiddle) {
  for (const double temperature : {10.0, 1.0, 1e-2, 1e-5, 1e-30}) {
    for (double u = 0.0; u < 1.0; u += 0.01) {
      const double jump = ingber_jump(u, temperature);
      EXPECT_LE(std::abs(jump), 1.0 + 1e-12) << "u " << u << " T " << temperature;
      EXPECT_NEAR(jump, -ingber_jump(1.0 - u, temperature), 1e-9);
    }
  }
}

TEST(IngberJump, NarrowsAsTheTemperatureFalls) {
  // The median jump (|2u - 1| = 1/2) is T * (sqrt(1 + 1/T) - 1), about sqrt(T)
  // when cold; the tails stay fat, so long jumps remain possible.
  EXPECT_NEAR(ingber_jump(0.75, 1.0), std::sqrt(2.0) - 1.0, 1e-12);
  EXPECT_LT(ingber_jump(0.75, 1e-3), 0.1 * ingber_jump(0.75, 1.0));
  EXPECT_LT(ingber_jump(0.75, 1e-6), 0.01 * ingber_jump(0.75, 1.0));
  EXPECT_GT(ingber_jump(0.999, 1e-6), 0.9);
}

TEST(Xoshiro256, SameSeedSameSequenceDifferentSeedDifferentSequence) {
  Xoshiro256 a(42);
  Xoshiro256 b(42);
  Xoshiro256 c(43);
  int differences = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t value = a.next();
    EXPECT_EQ(value, b.next());
    differences += value != c.next() ? 1 : 0;
  }
  EXPECT_EQ(differences, 100);
}

TEST(Xoshiro256, UniformIsInsideTheHalfOpenUnitIntervalWithMeanOneHalf) {
  Xoshiro256 random(1);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = random.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.01);
}

}  // namespace
}  // namespace planner::search
