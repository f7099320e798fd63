// The stage-1 evaluation (legality and potential-quality energy) gives the
// verdicts and energies recorded before its speed-ups (issue 19), on the
// bench's meshes: a fixed set of placements drawn over each search space,
// and the annealer's own trajectory (which any changed verdict or energy
// would divert). Recorded by the commit that added this test, before any
// change to the evaluation; energies compared after rounding to 1e-9, so
// only a real change fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/search/hand_object_search.hpp"
#include "planner/search/stage1_bench.hpp"

namespace planner::search {
namespace {

struct Golden {
  const char* mesh;
  int direction;
  int legal;                  // of kPlacements fixed placements
  std::uint64_t hash;         // FNV-1a over (verdict, energy rounded to 1e-9) per placement
  std::uint64_t evaluations;  // after kSteps annealing steps
  std::uint64_t legal_evaluations;
  std::uint64_t accepted_steps;
  double best_energy;
};

constexpr int kPlacements = 250;
constexpr std::size_t kSteps = 400;

// This test's printout (one row per mesh and direction), before the changes.
const std::vector<Golden> kGolden = {
    {"cylinder", 0, 130, 0x0eba60b17585fca8ull, 653, 400, 254, -0.183816454275},
    {"cylinder", 4, 130, 0x85ca9df4f0938a83ull, 593, 400, 267, 53.517876488047},
    {"sphere_mesh", 0, 127, 0xd038574b10d1c348ull, 658, 402, 197, -0.691399255476},
    {"sphere_mesh", 4, 131, 0x399d22ebacd49800ull, 726, 401, 198, -1.293402308872},
    {"mug", 0, 130, 0xeed438440dc472e1ull, 595, 402, 228, -0.683111761998},
    {"mug", 4, 120, 0x7704d8ff1169047cull, 602, 401, 265, 43.627421926962},
    {"airplane", 0, 177, 0x683cfe702c988153ull, 447, 407, 222, 77.647049228929},
    {"airplane", 4, 168, 0xab5501bd28d03392ull, 494, 407, 205, -0.644175875507},
    {"bowl", 0, 117, 0xd19641491fb7128cull, 623, 401, 274, -1.040866717266},
    {"bowl", 4, 123, 0x9540d73a5906e1a7ull, 770, 400, 212, -1.459704345291},
};

std::uint64_t fnv1a(std::uint64_t hash, std::uint64_t value) {
  for (int byte = 0; byte < 8; ++byte) {
    hash ^= (value >> (8 * byte)) & 0xffu;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

// Uniform in [0, 1) from the generator's bits, the same on every standard library.
double unit(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

Golden measure(const models::HandModel& hand, const Stage1BenchObject& entry,
               const models::SignedDistanceField& field, int direction) {
  HandObjectSearchConfig config;
  config.stage1.seed = 7 + static_cast<std::uint64_t>(direction);
  HandObjectSearch search(hand, entry.object, field, bench_reference_pose(entry.object, direction),
                          config);
  Golden result{entry.object.name.c_str(), direction, 0, 0xcbf29ce484222325ull, 0, 0, 0, 0.0};
  const ApproachSpace& space = search.planner().space();
  std::mt19937_64 random(1000 + static_cast<std::uint64_t>(direction));
  for (int i = 0; i < kPlacements; ++i) {
    SearchState state = space.default_state();
    for (std::size_t v = 0; v < space.variable_count(); ++v) {
      const SearchVariable& variable = space.variable(v);
      state.values[v] = variable.min_value + unit(random) * variable.range();
    }
    const Pose X_ObjectHand = search.planner().X_ObjectHand(state);
    const HandPlacement placement{(std::uint64_t{1} << 40) + static_cast<std::uint64_t>(i), state,
                                  space.amplitudes(state), X_ObjectHand};
    const bool legal = search.legality().is_legal(placement);
    const double energy = legal ? search.energy().energy(placement) : 0.0;
    result.legal += legal ? 1 : 0;
    result.hash = fnv1a(result.hash, legal ? 1 : 0);
    result.hash = fnv1a(result.hash, static_cast<std::uint64_t>(std::llround(energy * 1e9)));
  }
  search.planner().step(kSteps);
  const Stage1Statistics& statistics = search.planner().statistics();
  result.evaluations = statistics.evaluations;
  result.legal_evaluations = statistics.legal_evaluations;
  result.accepted_steps = statistics.accepted_steps;
  const CandidateBuffer& candidates = search.planner().candidates();
  result.best_energy = candidates.size() > 0 ? candidates[0].energy : NAN;
  return result;
}

TEST(Stage1EvaluationGolden, VerdictsAndEnergiesAreThoseRecordedOnTheBenchMeshes) {
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  std::size_t row = 0;
  for (const Stage1BenchObject& entry : stage1_bench_objects()) {
    const models::SignedDistanceField field(entry.object.mesh);
    for (const int direction : {0, 4}) {
      const Golden got = measure(hand, entry, field, direction);
      std::printf("    {\"%s\", %d, %d, 0x%016llxull, %llu, %llu, %llu, %.12f},\n", got.mesh,
                  got.direction, got.legal, static_cast<unsigned long long>(got.hash),
                  static_cast<unsigned long long>(got.evaluations),
                  static_cast<unsigned long long>(got.legal_evaluations),
                  static_cast<unsigned long long>(got.accepted_steps), got.best_energy);
      if (row >= kGolden.size()) {
        ADD_FAILURE() << "no recorded row for " << got.mesh << " direction " << direction;
        continue;
      }
      const Golden& want = kGolden[row++];
      EXPECT_EQ(std::string(got.mesh), want.mesh);
      EXPECT_EQ(got.direction, want.direction);
      EXPECT_EQ(got.legal, want.legal) << got.mesh << " direction " << direction;
      EXPECT_EQ(got.hash, want.hash) << got.mesh << " direction " << direction;
      EXPECT_EQ(got.evaluations, want.evaluations) << got.mesh << " direction " << direction;
      EXPECT_EQ(got.legal_evaluations, want.legal_evaluations) << got.mesh;
      EXPECT_EQ(got.accepted_steps, want.accepted_steps) << got.mesh;
      EXPECT_NEAR(got.best_energy, want.best_energy, 1e-9) << got.mesh;
    }
  }
  EXPECT_EQ(row, kGolden.size());
}

}  // namespace
}  // namespace planner::search
