// The posture wish's stage-1 energy term (posture_wish_energy.hpp) over a
// constant base energy.
#include "planner/search/posture_wish_energy.hpp"

#include <gtest/gtest.h>

#include <array>
#include <limits>

namespace planner::search {
namespace {

class ConstantEnergy final : public SearchEnergy {
 public:
  double energy(const HandPlacement&) noexcept override { return -0.25; }
};

double energy_at(PostureWishEnergy& energy, std::array<double, 2> amplitudes) {
  const SearchState state{};
  const Pose X_ObjectHand = Pose::Identity();
  return energy.energy({1, state, amplitudes, X_ObjectHand});
}

}  // namespace

TEST(PostureWishEnergy, AddsTheWeightedSquaredDistanceInChannelUnits) {
  ConstantEnergy base;
  PostureWishEnergy energy(base);
  EXPECT_DOUBLE_EQ(energy_at(energy, {0.3, 0.7}), -0.25) << "no wish: the base energy";
  const std::array<double, 2> wish{0.5, 0.0};
  const std::array<double, 2> scales{2.0, 4.0};
  energy.set_wish(wish, 0b01, 3.0, scales);
  EXPECT_TRUE(energy.has_wish());
  EXPECT_TRUE(energy.wishes(0));
  EXPECT_FALSE(energy.wishes(1));
  EXPECT_DOUBLE_EQ(energy_at(energy, {0.5, 9.0}), -0.25) << "at the wish; eigengrasp 1 is free";
  // 1.5 off at scale 2: 0.75 channel units, squared 0.5625, times 3.
  EXPECT_NEAR(energy_at(energy, {2.0, 0.0}), -0.25 + 3.0 * 0.5625, 1e-12);
  EXPECT_NEAR(energy_at(energy, {-1.0, 0.0}), -0.25 + 3.0 * 0.5625, 1e-12) << "symmetric";
}

TEST(PostureWishEnergy, IgnoresWishesItCannotUse) {
  ConstantEnergy base;
  PostureWishEnergy energy(base);
  const std::array<double, 2> wish{0.5, std::numeric_limits<double>::quiet_NaN()};
  const std::array<double, 2> scales{0.0, 1.0};
  energy.set_wish(wish, 0b11, 1.0, scales);  // no scale for 0, NaN for 1
  EXPECT_FALSE(energy.has_wish());
  const std::array<double, 2> fine{0.5, 0.5};
  energy.set_wish(fine, 0b11, 0.0, scales);  // weight 0
  EXPECT_FALSE(energy.has_wish());
  energy.set_wish(fine, 0b11, std::numeric_limits<double>::quiet_NaN(), scales);
  EXPECT_FALSE(energy.has_wish());
  const std::array<double, 2> unit_scales{1.0, 1.0};
  energy.set_wish(fine, 0b11, 1.0, unit_scales);
  EXPECT_TRUE(energy.has_wish());
  energy.set_wish(fine, 0, 1.0, scales);  // mask 0 ends it
  EXPECT_FALSE(energy.has_wish());
  EXPECT_DOUBLE_EQ(energy_at(energy, {3.0, 3.0}), -0.25);
}

}  // namespace planner::search
