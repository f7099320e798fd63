// The simulated motors of hands without a CAN model, through the firmware's
// HandActuator port: position targets are tracked at the given speed, "close"
// runs every closing DOF to its limit in free space, and a DOF whose links
// touch the object does not move into it.
#include "sim/simulated_motor_hand.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "sim/dof_contact_physics.hpp"
#include "sim/simulated_motor_actuator.hpp"

namespace {

constexpr hal::TimeNs kStepNs = 1'000'000;

struct MotorBench {
  planner::models::OdeThreadScope ode;
  planner::models::HandModel hand = planner::models::load_hand("dlr");
  planner::models::ObjectModel object = planner::models::load_object_by_name_or_path("cylinder");
  sim::DofContactPhysics physics{hand, object};
  sim::MotorHandLink link;
  std::vector<double> speeds = std::vector<double>(hand.dof_count(), 2.0);
  std::vector<double> open = lower_limits();
  sim::SimulatedMotorHand motors{hand, physics, link, speeds, open};
  sim::SimulatedMotorActuator actuator{link, hand};
  hal::TimeNs now_ns = 0;

  std::vector<double> lower_limits() const {
    std::vector<double> values;
    for (const auto& dof : hand.dofs()) {
      values.push_back(dof.lower);
    }
    return values;
  }
  void place_hand(const planner::Vector3& offset_from_centre_m) {
    planner::Pose X_ObjectHand = planner::Pose::Identity();
    X_ObjectHand.translation() = object.mass.center_of_mass_m + offset_from_centre_m;
    physics.set_hand_pose(X_ObjectHand);
  }
  void run_for(double seconds) {
    const auto steps = static_cast<int>(std::lround(seconds * 1e9 / kStepNs));
    for (int i = 0; i < steps; ++i) {
      now_ns += kStepNs;
      motors.step(now_ns);
    }
  }
};

TEST(SimulatedMotorHand, TracksPositionTargetsAtItsSpeedAndReportsThemAsFeedback) {
  MotorBench bench;
  bench.place_hand(planner::Vector3(1.0, 0.0, 0.0));  // far from the object
  bench.run_for(0.001);                               // power-up: first state
  std::vector<double> targets = bench.open;
  targets[1] = std::min(bench.hand.dofs()[1].upper, targets[1] + 0.5);
  ASSERT_EQ(bench.actuator.set_position_targets(targets), hal::Status::ok);
  bench.run_for(0.1);  // 2 rad/s: 0.2 rad of the way
  firmware::HandFeedback feedback;
  ASSERT_EQ(bench.actuator.read_feedback(feedback), hal::Status::ok);
  EXPECT_NEAR(feedback.position_rad[1], bench.open[1] + 0.2, 1e-6);
  EXPECT_TRUE(feedback.moving);
  EXPECT_EQ(bench.actuator.read_feedback(feedback), hal::Status::would_block) << "nothing new";
  bench.run_for(0.5);
  ASSERT_EQ(bench.actuator.read_feedback(feedback), hal::Status::ok);
  EXPECT_NEAR(feedback.position_rad[1], targets[1], 1e-9);
  EXPECT_FALSE(feedback.moving);
}

TEST(SimulatedMotorHand, CloseInFreeSpaceRunsEveryClosingDofToItsLimit) {
  MotorBench bench;
  bench.place_hand(planner::Vector3(1.0, 0.0, 0.0));
  ASSERT_EQ(bench.actuator.close_with_torque_stop(0.4), hal::Status::ok);
  bench.run_for(5.0);
  for (std::size_t i = 0; i < bench.hand.dof_count(); ++i) {
    const auto& dof = bench.hand.dofs()[i];
    const double expected = dof.closing_velocity_per_s > 0.0   ? dof.upper
                            : dof.closing_velocity_per_s < 0.0 ? dof.lower
                                                               : bench.open[i];
    EXPECT_NEAR(bench.motors.dofs_rad()[i], expected, 1e-9) << dof.name;
  }
  EXPECT_EQ(bench.motors.dofs_stopped_on_contact(), 0U);
}

TEST(SimulatedMotorHand, DofsWhoseLinksTouchTheObjectDoNotCloseIntoIt) {
  MotorBench bench;
  // A wrist position where a closing DOF's links already touch the cylinder
  // in the open posture (searched on a 2 cm grid around the centre).
  planner::models::LinkMask closing_links = 0;
  for (std::size_t i = 0; i < bench.hand.dof_count(); ++i) {
    if (bench.hand.dofs()[i].closing_velocity_per_s != 0.0) {
      closing_links |= bench.physics.dof_links(i);
    }
  }
  bool found = false;
  for (int x = -8; x <= 8 && !found; ++x) {
    for (int z = -8; z <= 8 && !found; ++z) {
      bench.place_hand(planner::Vector3(0.02 * x, 0.0, 0.02 * z));
      found = bench.physics.touching_links(bench.open, closing_links) != 0;
    }
  }
  ASSERT_TRUE(found);
  const planner::models::LinkMask touching =
      bench.physics.touching_links(bench.open, closing_links);
  ASSERT_EQ(bench.actuator.close_with_torque_stop(0.4), hal::Status::ok);
  bench.run_for(1.0);
  std::uint32_t held = 0;
  for (std::size_t i = 0; i < bench.hand.dof_count(); ++i) {
    const bool closing = bench.hand.dofs()[i].closing_velocity_per_s != 0.0;
    if (closing && (bench.physics.dof_links(i) & touching) != 0) {
      EXPECT_EQ(bench.motors.dofs_rad()[i], bench.open[i]) << bench.hand.dofs()[i].name;
      ++held;
    }
  }
  EXPECT_GT(held, 0U);
  EXPECT_GE(bench.motors.dofs_stopped_on_contact(), held);
}

TEST(SimulatedMotorHand, StopLeavesTheJointsWhereTheyAre) {
  MotorBench bench;
  bench.place_hand(planner::Vector3(1.0, 0.0, 0.0));
  ASSERT_EQ(bench.actuator.close_with_torque_stop(0.4), hal::Status::ok);
  bench.run_for(0.1);
  ASSERT_EQ(bench.actuator.stop(), hal::Status::ok);
  bench.run_for(0.001);
  const std::vector<double> stopped(bench.motors.dofs_rad().begin(), bench.motors.dofs_rad().end());
  bench.run_for(1.0);
  EXPECT_EQ(std::vector<double>(bench.motors.dofs_rad().begin(), bench.motors.dofs_rad().end()),
            stopped);
  EXPECT_EQ(bench.motors.mode(), sim::MotorMode::idle);
}

}  // namespace
