// The issue-5 measurement of the stage-1 energy space's effect on stage 2:
// consistent counts for one object with tiny counts, and the collection the
// 3-D space measures is the one collect_pregrasps makes by default.
#include <gtest/gtest.h>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/models/signed_distance_field.hpp"
#include "planner/online/stage2_bench.hpp"

namespace {

using planner::online::EnergySpaceEffect;
using planner::online::Stage2BenchOptions;
using planner::search::PotentialQualitySpace;

Stage2BenchOptions tiny_options() {
  Stage2BenchOptions options;
  options.objects = {"cylinder"};
  options.candidates_per_object = 3;
  options.stage1_steps_per_direction = 100;
  return options;
}

void expect_consistent(const EnergySpaceEffect& effect, const Stage2BenchOptions& options) {
  EXPECT_EQ(effect.objects, 1u);
  EXPECT_EQ(effect.stage1_steps, 8 * options.stage1_steps_per_direction);
  EXPECT_LE(effect.candidates, options.candidates_per_object);
  EXPECT_LE(effect.closings, effect.candidates);
  EXPECT_LE(effect.force_closure, effect.closings);
  EXPECT_LE(effect.accepted, effect.force_closure);
  EXPECT_GE(effect.force_closure_rate, 0.0);
  EXPECT_LE(effect.force_closure_rate, 1.0);
  EXPECT_LE(effect.accepted_rate, effect.force_closure_rate);
  EXPECT_GT(effect.stage1_cpu_s, 0.0);
}

TEST(EnergySpaceEffect, CountsAreConsistentInBothSpaces) {
  const Stage2BenchOptions options = tiny_options();
  const planner::online::EnergySpaceComparison both =
      planner::online::measure_energy_space_effects(options);
  EXPECT_EQ(both.force_3d.space, "force_3d");
  EXPECT_EQ(both.wrench_6d.space, "wrench_6d");
  expect_consistent(both.force_3d, options);
  expect_consistent(both.wrench_6d, options);
}

TEST(EnergySpaceEffect, ForceSpaceCollectsWhatCollectPregraspsDoesByDefault) {
  const Stage2BenchOptions options = tiny_options();
  const EnergySpaceEffect effect =
      planner::online::measure_energy_space_effect(options, PotentialQualitySpace::force_3d);
  const planner::models::OdeThreadScope ode;
  const auto hand = planner::models::load_hand("barrett");
  const auto object = planner::models::make_builtin_object("cylinder");
  const planner::models::SignedDistanceField field(object.mesh);
  EXPECT_EQ(planner::online::collect_pregrasps(hand, object, field, options).size(),
            effect.candidates);
}

}  // namespace
