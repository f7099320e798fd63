// Assembly of the on-line planner for a hand and an object (see
// online_grasp_planner.hpp).
#include "planner/online/online_grasp_planner.hpp"

#include <algorithm>
#include <thread>

#include "planner/search/random.hpp"

namespace planner::online {

search::HandObjectSearchConfig online_search_config() {
  search::HandObjectSearchConfig config;
  config.stage1.candidate_energy_threshold = kOnlineCandidateEnergy;
  return config;
}

namespace {
// SplitMix64's finaliser of (seed, tester): a stream unrelated to stage 1's
// and to the neighbouring runs' seeds (benchmarks use seed + direction).
std::uint64_t idle_search_seed(std::uint64_t seed, std::size_t tester) noexcept {
  return search::splitmix64_mix(seed ^ ((tester + 1) * 0x9E3779B97F4A7C15ull));
}
}  // namespace

std::size_t default_tester_count() noexcept {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 1 ? cores - 1 : 1;
}

OnlineGraspPlanner::OnlineGraspPlanner(const models::HandModel& hand,
                                       const models::ObjectModel& object,
                                       const OnlineGraspPlannerConfig& config,
                                       const MonotonicClock& clock,
                                       LatestValueBox<HandPoseInput>& hand_input,
                                       LatestValueBox<SolutionSnapshot>& snapshot_output,
                                       const Pose& initial_X_ObjectHand) {
  distance_field_ = std::make_unique<models::SignedDistanceField>(object.mesh);
  clearance_ = std::make_unique<closing::ClearanceField>(object, *distance_field_);
  samples_ =
      std::make_unique<closing::LinkSurfaceSamples>(hand, config.check.closing.sample_spacing_m);
  search::HandObjectSearchConfig search_config = config.search;
  search_config.stage1.seed = config.seed;
  search_ = std::make_unique<AnnealingSearch>(hand, object, *distance_field_, search_config,
                                              config.search_flow);
  const std::size_t tester_count = std::max<std::size_t>(1, config.tester_count);
  for (std::size_t i = 0; i < tester_count; ++i) {
    testers_.push_back(std::make_unique<ClosingGraspTester>(hand, object, *clearance_, *samples_,
                                                            config.check, clock, config.refinement,
                                                            config.hold_check));
    tester_pointers_.push_back(testers_.back().get());
    if (config.tester_idle_search) {
      search::HandObjectSearchConfig idle_config = search_config;
      idle_config.stage1.seed = idle_search_seed(config.seed, i);
      // Stage 1 offers the seed pre-grasps along the user's approach; the
      // same ones from every tester would only be closed again.
      idle_config.seed_standoffs_m.clear();
      idle_searches_.push_back(std::make_unique<AnnealingSearch>(hand, object, *distance_field_,
                                                                 idle_config, config.search_flow));
      idle_search_pointers_.push_back(idle_searches_.back().get());
    }
  }
  OnlinePlannerConfig pipeline_config = config.pipeline;
  pipeline_config.ranking.approach_axis_Hand = hand.X_HandApproach().linear().col(2);
  pipeline_config.hold_check = config.hold_check.enabled;
  pipeline_ = std::make_unique<OnlinePlanner>(pipeline_config, *search_, tester_pointers_, clock,
                                              hand_input, snapshot_output, initial_X_ObjectHand,
                                              idle_search_pointers_);
}

OnlineGraspPlanner::~OnlineGraspPlanner() {
  pipeline_.reset();
}

}  // namespace planner::online
