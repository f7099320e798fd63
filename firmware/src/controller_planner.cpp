// Builds the on-line planner from the controller configuration.
#include "firmware/controller_planner.hpp"

#include <cmath>
#include <exception>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"

namespace firmware {

namespace {

// Until the first tracker sample arrives the planner searches from a hand
// 15 cm from the object's centre along the object's +x axis, approach axis
// pointing at the centre (grasp-tool plan's default placement).
constexpr double kStandoffDistance_m = 0.15;

planner::Pose standoff_X_ObjectHand(const planner::models::HandModel& hand,
                                    const planner::models::ObjectModel& object) {
  const planner::Vector3 from_Object = planner::Vector3::UnitX();
  const planner::Vector3 approach_Object = -from_Object;
  planner::Matrix3 R_ObjectApproach;
  R_ObjectApproach.col(2) = approach_Object;
  R_ObjectApproach.col(0) = planner::Vector3::UnitZ();
  R_ObjectApproach.col(1) = R_ObjectApproach.col(2).cross(R_ObjectApproach.col(0));
  planner::Pose X_ObjectHand = planner::Pose::Identity();
  X_ObjectHand.linear() = R_ObjectApproach * hand.X_HandApproach().linear().transpose();
  X_ObjectHand.translation() = object.mass.center_of_mass_m + kStandoffDistance_m * from_Object;
  return X_ObjectHand;
}

}  // namespace

planner::online::OnlineGraspPlannerConfig planner_config_for(const ControllerConfig& config) {
  planner::online::OnlineGraspPlannerConfig planner_config;
  planner_config.tester_count = config.planner.tester_threads;
  planner_config.seed = config.planner.seed;
  planner_config.tester_idle_search = config.planner.tester_idle_search;
  planner_config.hold_check.enabled = config.planner.hold_check;
  planner_config.pipeline.slice_period_ns =
      static_cast<std::int64_t>(std::llround(config.planner.slice_s * 1e9));
  if (config.planner.lockstep) {
    // One tester lane: the deterministic slice tests with the first one.
    planner_config.tester_count = 1;
    planner_config.pipeline.deterministic_stage1_steps =
        config.planner.lockstep->stage1_steps_per_slice;
    planner_config.pipeline.deterministic_tests = config.planner.lockstep->tests_per_slice;
  }
  return planner_config;
}

ControllerPlanner::ControllerPlanner(const hal::Clock& clock)
    : clock_(clock),
      hand_box_(std::make_unique<HandPoseBox>()),
      snapshot_box_(std::make_unique<SnapshotBox>()) {}

ControllerPlanner::~ControllerPlanner() {
  stop();
}

std::unique_ptr<ControllerPlanner> ControllerPlanner::build(const ControllerConfig& config,
                                                            const hal::Clock& clock,
                                                            std::string& error,
                                                            SnapshotRouting routing) {
  std::unique_ptr<ControllerPlanner> built(new ControllerPlanner(clock));
  if (routing == SnapshotRouting::relayed) {
    built->loop_box_ = std::make_unique<SnapshotBox>();
  }
  built->lockstep_ = config.planner.lockstep.has_value();
  try {
    built->hand_ = std::make_unique<planner::models::HandModel>(planner::models::load_hand(
        config.hand_model, planner::models::PackagePath::default_path(config.models_dir)));
  } catch (const std::exception& problem) {
    // A models_dir without hands/ is that key's fault, not the model name's.
    error = std::string(config.models_dir.empty() ? "key 'hand.model': "
                                                  : "key 'hand.models_dir' or 'hand.model': ") +
            problem.what();
    return nullptr;
  }
  std::vector<std::string_view> model_dofs;
  for (const planner::models::Dof& dof : built->hand_->dofs()) {
    model_dofs.push_back(dof.name);
  }
  error = config.dof_order_error("the hand model '" + config.hand_model + "'", model_dofs);
  if (!error.empty()) {
    return nullptr;
  }
  if (built->hand_->dof_count() > planner::online::kMaxSolutionDofs) {
    error = "key 'hand.model': more DOFs than a planner solution holds";
    return nullptr;
  }
  try {
    built->object_ =
        std::make_unique<planner::models::ObjectModel>(planner::models::load_object_by_name_or_path(
            config.object_mesh, config.planner.object_scale));
  } catch (const std::exception& problem) {
    error = "key 'object.mesh': " + std::string(problem.what());
    return nullptr;
  }

  const planner::online::OnlineGraspPlannerConfig planner_config = planner_config_for(config);
  try {
    built->planner_ = std::make_unique<planner::online::OnlineGraspPlanner>(
        *built->hand_, *built->object_, planner_config, built->clock_, *built->hand_box_,
        *built->snapshot_box_, standoff_X_ObjectHand(*built->hand_, *built->object_));
  } catch (const std::exception& problem) {
    error = "planner for hand '" + config.hand_model + "' and object '" + config.object_mesh +
            "': " + problem.what();
    return nullptr;
  }
  built->tester_count_ = planner_config.tester_count;
  return built;
}

bool ControllerPlanner::start(planner::online::Executor& executor) {
  if (lockstep_) {
    return true;
  }
  if (planner_->start(executor)) {
    return true;
  }
  planner_->stop();
  return false;
}

void ControllerPlanner::stop() noexcept {
  if (planner_) {
    planner_->stop();
  }
}

void ControllerPlanner::run_deterministic_slice() noexcept {
  planner_->run_deterministic_slice();
}

bool ControllerPlanner::take_newest(planner::online::SolutionSnapshot& seen) noexcept {
  const planner::online::SolutionSnapshot* fresh = snapshot_box_->read();
  if (loop_box_ == nullptr || fresh == nullptr || fresh->sequence == seen.sequence) {
    return false;
  }
  seen = *fresh;
  return true;
}

void ControllerPlanner::relay_to_loop(const planner::online::SolutionSnapshot& snapshot) noexcept {
  if (loop_box_ != nullptr) {
    loop_box_->write(snapshot);
  }
}

bool ControllerPlanner::relay_newest(planner::online::SolutionSnapshot& seen) noexcept {
  if (!take_newest(seen)) {
    return false;
  }
  relay_to_loop(seen);
  return true;
}

bool ControllerPlanner::running() const noexcept {
  return planner_ && planner_->pipeline().running();
}

PlannerCounters ControllerPlanner::counters() const noexcept {
  return {planner_->stage1_evaluations(), planner_->pipeline().counters()};
}

}  // namespace firmware
