// handctl configuration: the shipped file parses; each kind of bad key gives
// an error naming the key, its line and the problem.
#include "firmware/config_parser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>

#include "doubles.hpp"
#include "firmware/controller_planner.hpp"

namespace {

using firmware_test::kShippedConfig;

// A small valid file; tests break one key at a time.
std::string minimal(const std::string& extra = "", const std::string& dof_extra = "",
                    const std::string& torque = "0.4") {
  return "hand:\n"
         "  model: barrett\n"
         "  close_torque_nm: " +
         torque +
         "\n"
         "  max_close_torque_nm: 0.6\n"
         "  dofs:\n"
         "    - name: finger1\n"
         "      min_rad: 0\n"
         "      max_rad: 2.44\n"
         "      open_rad: 0\n"
         "      max_velocity_rad_s: 2\n"
         "      max_acceleration_rad_s2: 40\n"
         "      max_step_rad: 0.02\n" +
         dof_extra +
         "can: {interface: vcan0}\n"
         "tracker: {port: /dev/ttyUSB0}\n"
         "input: {device: /dev/input/event3}\n"
         "object:\n"
         "  mesh: mug\n"
         "  X_WorldObject: {xyz: [0.5, 0, 0]}\n"
         "X_WorldTracker: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n" +
         extra;
}

firmware::ConfigError error_of(const std::string& text) {
  const firmware::ConfigResult result = firmware::parse_config(text, "test.yaml");
  EXPECT_FALSE(result.ok()) << "expected an error for:\n" << text;
  return result.error;
}

TEST(ConfigParser, ShippedConfigurationParses) {
  const firmware::ConfigResult result = firmware::load_config_file(kShippedConfig);
  ASSERT_TRUE(result.ok()) << result.error.message();
  const firmware::ControllerConfig& config = *result.config;
  EXPECT_EQ(config.hand_model, "barrett");
  EXPECT_EQ(config.planner.tester_threads, 1U);
  EXPECT_DOUBLE_EQ(config.planner.slice_s, 0.2);
  ASSERT_EQ(config.dofs.size(), 4U);
  EXPECT_EQ(config.dofs[0].name, "spread");
  EXPECT_FALSE(config.dofs[0].opens_with_distance);
  EXPECT_TRUE(config.dofs[1].opens_with_distance);
  EXPECT_DOUBLE_EQ(config.dofs[1].limits.max_rad, 2.4435);
  EXPECT_EQ(config.can_interface, "can0");
  EXPECT_EQ(config.tracker.baud, 115200U);
  EXPECT_DOUBLE_EQ(config.rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(config.watchdogs.tracker_silent_s, 0.1);
  EXPECT_DOUBLE_EQ(config.interaction.open_distance_m, 0.2);
  EXPECT_NEAR(config.mounting.X_WorldObject.translation().x(), 0.5, 1e-12);
  const auto& rt = firmware::thread_spec(config.threads, firmware::ThreadRole::rt_loop);
  EXPECT_EQ(rt.policy, firmware::SchedulingPolicy::fifo);
  EXPECT_EQ(rt.priority, 80);
  EXPECT_EQ(rt.cpu, 0);
  EXPECT_EQ(rt.stack_bytes, 256U * 1024U);
}

TEST(ConfigParser, MinimalFileGetsTheDefaults) {
  const firmware::ConfigResult result = firmware::parse_config(minimal(), "test.yaml");
  ASSERT_TRUE(result.ok()) << result.error.message();
  EXPECT_DOUBLE_EQ(result.config->rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(result.config->watchdogs.tracker_silent_s, 0.1);
  EXPECT_EQ(result.config->tracker.format, "position-angles");
  EXPECT_EQ(result.config->models_dir, "");  // looked up at run time
}

TEST(ConfigParser, TheWristFilterIsOnByDefaultAndEveryKeyIsRead) {
  const firmware::ConfigResult defaults = firmware::parse_config(minimal(), "test.yaml");
  ASSERT_TRUE(defaults.ok()) << defaults.error.message();
  EXPECT_TRUE(defaults.config->tracker.filter.enabled);
  std::string text = minimal();
  text.replace(text.find("tracker: {port: /dev/ttyUSB0}"), 29,
               "tracker: {port: /dev/ttyUSB0, filter: {enabled: false, "
               "acceleration_density_m2_per_s3: 3, angular_acceleration_density_rad2_per_s3: 30, "
               "noise_time_constant_s: 1.5, max_gap_s: 0.4}}");
  const firmware::ConfigResult result = firmware::parse_config(text, "test.yaml");
  ASSERT_TRUE(result.ok()) << result.error.message();
  const firmware::WristFilterConfig& filter = result.config->tracker.filter;
  EXPECT_FALSE(filter.enabled);
  EXPECT_DOUBLE_EQ(filter.acceleration_density_m2_per_s3, 3.0);
  EXPECT_DOUBLE_EQ(filter.angular_acceleration_density_rad2_per_s3, 30.0);
  EXPECT_DOUBLE_EQ(filter.noise_time_constant_s, 1.5);
  EXPECT_DOUBLE_EQ(filter.max_gap_s, 0.4);
  std::string bad = minimal();
  bad.replace(bad.find("tracker: {port: /dev/ttyUSB0}"), 29,
              "tracker: {port: /dev/ttyUSB0, filter: {max_gap_s: 0}}");
  EXPECT_EQ(error_of(bad).key, "tracker.filter.max_gap_s");
}

TEST(ConfigParser, PostureChannelsAreOffByDefaultAndEveryKeyIsRead) {
  const firmware::ConfigResult defaults = firmware::parse_config(minimal(), "test.yaml");
  ASSERT_TRUE(defaults.ok()) << defaults.error.message();
  EXPECT_FALSE(defaults.config->posture_channel.enabled);
  const firmware::ConfigResult result = firmware::parse_config(
      minimal("posture_channel:\n  enabled: true\n  device: /dev/input/event7\n"
              "  channels:\n    - {axis: ABS_GAS, eigengrasp: 1, amplitude_at_0: -0.5, "
              "amplitude_at_1: 1.5}\n    - {axis: ABS_RX}\n"
              "  stale_after_s: 0.2\n  smoothing_time_constant_s: 0.1\n"
              "  max_rate_per_s: 4\n  planner_weight: 3\n  selection_weight: 0.5\n"),
      "test.yaml");
  ASSERT_TRUE(result.ok()) << result.error.message();
  const firmware::PostureChannelConfig& channels = result.config->posture_channel;
  EXPECT_TRUE(channels.enabled);
  EXPECT_EQ(channels.device, "/dev/input/event7");
  ASSERT_EQ(channels.channel_count, 2u);
  EXPECT_EQ(channels.channels[0].axis, "ABS_GAS");
  EXPECT_EQ(channels.channels[0].eigengrasp, 1u);
  EXPECT_DOUBLE_EQ(channels.channels[0].amplitude_at_0, -0.5);
  EXPECT_DOUBLE_EQ(channels.channels[0].amplitude_at_1, 1.5);
  EXPECT_EQ(channels.channels[1].axis, "ABS_RX");
  EXPECT_TRUE(std::isnan(channels.channels[1].amplitude_at_0)) << "unset: the eigengrasp's range";
  EXPECT_DOUBLE_EQ(channels.stale_after_s, 0.2);
  EXPECT_DOUBLE_EQ(channels.smoothing_time_constant_s, 0.1);
  EXPECT_DOUBLE_EQ(channels.max_rate_per_s, 4.0);
  EXPECT_DOUBLE_EQ(channels.planner_weight, 3.0);
  EXPECT_DOUBLE_EQ(result.config->interaction_params().selection.wish_weight, 0.5);
  EXPECT_EQ(error_of(minimal("posture_channel:\n  channels:\n    - {axis: KEY_A}\n")).key,
            "posture_channel.channels[0].axis");
  EXPECT_EQ(error_of(minimal("posture_channel:\n  channels: [{}, {}, {}]\n")).key,
            "posture_channel.channels");
  EXPECT_EQ(error_of(minimal("posture_channel:\n  stale_after_s: 0\n")).key,
            "posture_channel.stale_after_s");
}

TEST(ConfigParser, ModelsDirIsTakenAsGiven) {
  std::string text = minimal();
  text.replace(text.find("  model: barrett\n"), 17,
               "  model: barrett\n  models_dir: /opt/hand/models\n");
  const firmware::ConfigResult result = firmware::parse_config(text, "test.yaml");
  ASSERT_TRUE(result.ok()) << result.error.message();
  EXPECT_EQ(result.config->models_dir, "/opt/hand/models");
}

TEST(ConfigParser, ThreadOverridesChangeOnlyTheGivenFields) {
  const auto result = firmware::parse_config(
      minimal("threads:\n  rt_loop: {priority: 60}\n  logger: {cpu: 1}\n"), "test.yaml");
  ASSERT_TRUE(result.ok()) << result.error.message();
  const auto& rt = firmware::thread_spec(result.config->threads, firmware::ThreadRole::rt_loop);
  EXPECT_EQ(rt.priority, 60);
  EXPECT_EQ(rt.cpu, 0);
  EXPECT_EQ(firmware::thread_spec(result.config->threads, firmware::ThreadRole::logger).cpu, 1);
}

TEST(ConfigParser, UnknownKeyIsNamedWithItsLine) {
  const auto error = error_of(minimal("rt:\n  rate_hzz: 500\n"));
  EXPECT_EQ(error.key, "rt.rate_hzz");
  EXPECT_EQ(error.line, 21);
  EXPECT_NE(error.problem.find("unknown key"), std::string::npos);
  EXPECT_NE(error.problem.find("rate_hz"), std::string::npos);  // lists what is allowed
  EXPECT_EQ(error.message().rfind("test.yaml:21: key 'rt.rate_hzz': unknown key", 0), 0U);
}

TEST(ConfigParser, MissingRequiredKeyIsNamed) {
  std::string text = minimal();
  text.replace(text.find("can: {interface: vcan0}\n"), 24, "");
  EXPECT_EQ(error_of(text).key, "can");
  EXPECT_NE(error_of(text).problem.find("required"), std::string::npos);
}

TEST(ConfigParser, WrongTypeIsNamed) {
  const auto error = error_of(minimal("rt:\n  rate_hz: fast\n"));
  EXPECT_EQ(error.key, "rt.rate_hz");
  EXPECT_EQ(error.problem, "must be a number, got 'fast'");
}

TEST(ConfigParser, TesterIdleSearchCanBeTurnedOffAndMustBeABoolean) {
  EXPECT_TRUE(firmware::parse_config(minimal(), "test.yaml").config->planner.tester_idle_search);
  const firmware::ConfigResult off =
      firmware::parse_config(minimal("planner:\n  tester_idle_search: false\n"), "test.yaml");
  ASSERT_TRUE(off.ok()) << off.error.message();
  EXPECT_FALSE(off.config->planner.tester_idle_search);
  const auto error = error_of(minimal("planner:\n  tester_idle_search: sometimes\n"));
  EXPECT_EQ(error.key, "planner.tester_idle_search");
}

TEST(ConfigParser, HoldCheckIsOnByDefaultAndCanBeTurnedOff) {
  const firmware::ConfigResult defaults = firmware::parse_config(minimal(), "test.yaml");
  ASSERT_TRUE(defaults.ok()) << defaults.error.message();
  EXPECT_TRUE(defaults.config->planner.hold_check);
  EXPECT_TRUE(firmware::planner_config_for(*defaults.config).hold_check.enabled);
  const firmware::ConfigResult off =
      firmware::parse_config(minimal("planner:\n  hold_check: false\n"), "test.yaml");
  ASSERT_TRUE(off.ok()) << off.error.message();
  EXPECT_FALSE(firmware::planner_config_for(*off.config).hold_check.enabled);
  EXPECT_EQ(error_of(minimal("planner:\n  hold_check: 2\n")).key, "planner.hold_check");
}

TEST(ConfigParser, OutOfRangeIsNamed) {
  const auto error = error_of(minimal("rt:\n  rate_hz: 0\n"));
  EXPECT_EQ(error.key, "rt.rate_hz");
  EXPECT_NE(error.problem.find("must be in [10, 10000]"), std::string::npos);
}

TEST(ConfigParser, InconsistentJointLimitsAreNamed) {
  std::string text = minimal();
  text.replace(text.find("max_rad: 2.44"), 13, "max_rad: -1");
  EXPECT_EQ(error_of(text).key, "hand.dofs[0].max_rad");
}

TEST(ConfigParser, OpenPostureOutsideTheLimitsIsNamed) {
  std::string text = minimal();
  text.replace(text.find("open_rad: 0"), 11, "open_rad: 3");
  EXPECT_EQ(error_of(text).key, "hand.dofs[0].open_rad");
}

TEST(ConfigParser, CloseTorqueAboveItsCeilingIsNamed) {
  const auto error = error_of(minimal("", "", "0.9"));
  EXPECT_EQ(error.key, "hand.close_torque_nm");
}

TEST(ConfigParser, PosesAreXyzAndRpy) {
  std::string text = minimal();
  text.replace(text.find("X_WorldObject: {xyz: [0.5, 0, 0]}"), 33,
               "X_WorldObject: {xyz: [0.5, 0, 0.1], rpy: [0, 0, 1.5707963267948966]}");
  const firmware::ConfigResult result = firmware::parse_config(text, "test.yaml");
  ASSERT_TRUE(result.ok()) << result.error.message();
  const planner::Pose& X = result.config->mounting.X_WorldObject;
  EXPECT_TRUE(X.translation().isApprox(planner::Vector3(0.5, 0, 0.1)));
  EXPECT_TRUE((X.linear() * planner::Vector3::UnitX()).isApprox(planner::Vector3::UnitY()));
  EXPECT_TRUE(result.config->mounting.X_WristHand.isApprox(planner::Pose::Identity()));
}

TEST(ConfigParser, TheOldMatrixPoseFormSaysWhatTheSyntaxIsNow) {
  std::string text = minimal();
  text.replace(text.find("X_WorldTracker: {xyz: [0, 0, 0], rpy: [0, 0, 0]}"), 48,
               "X_WorldTracker: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]");
  const auto error = error_of(text);
  EXPECT_EQ(error.key, "X_WorldTracker");
  EXPECT_EQ(error.line, 19);
  EXPECT_NE(error.problem.find("a pose is now {xyz: [x, y, z], rpy: [roll, pitch, yaw]}"),
            std::string::npos)
      << error.problem;
  EXPECT_NE(error.problem.find("no longer read"), std::string::npos) << error.problem;
}

TEST(ConfigParser, ABadPosePartIsNamed) {
  std::string text = minimal();
  text.replace(text.find("X_WorldTracker: {xyz: [0, 0, 0], rpy: [0, 0, 0]}"), 48,
               "X_WorldTracker: {xyz: [0, 0, .nan]}");
  const auto error = error_of(text);
  EXPECT_EQ(error.key, "X_WorldTracker.xyz[2]");
  EXPECT_EQ(error.line, 19);
  EXPECT_NE(error.problem.find("finite"), std::string::npos) << error.problem;
}

TEST(ConfigParser, BadChoiceIsNamedWithTheChoices) {
  const auto error =
      error_of(minimal().replace(minimal().find("tracker: {port: /dev/ttyUSB0}"), 29,
                                 "tracker: {port: /dev/ttyUSB0, format: quaternion}"));
  EXPECT_EQ(error.key, "tracker.format");
  EXPECT_NE(error.problem.find("position-angles, position-matrix"), std::string::npos);
}

TEST(ConfigParser, UnsupportedBaudRateIsNamed) {
  const auto error = error_of(minimal().replace(minimal().find("tracker: {port: /dev/ttyUSB0}"), 29,
                                                "tracker: {port: /dev/ttyUSB0, baud: 12345}"));
  EXPECT_EQ(error.key, "tracker.baud");
}

TEST(ConfigParser, UnknownKeyNameIsNamed) {
  const auto error =
      error_of(minimal().replace(minimal().find("input: {device: /dev/input/event3}"), 34,
                                 "input: {device: /dev/input/event3, close_key: KEY_CLOSE}"));
  EXPECT_EQ(error.key, "input.close_key");
  EXPECT_NE(error.problem.find("KEY_CLOSE"), std::string::npos);
}

TEST(ConfigParser, UnknownThreadIsNamed) {
  EXPECT_EQ(error_of(minimal("threads:\n  gui: {priority: 3}\n")).key, "threads.gui");
}

TEST(ConfigParser, FifoThreadWithoutPriorityIsRejected) {
  EXPECT_EQ(error_of(minimal("threads:\n  logger: {policy: fifo}\n")).key,
            "threads.logger.priority");
}

TEST(ConfigParser, TooManyDofsAreRejected) {
  std::string dofs;
  for (int index = 0; index < 21; ++index) {
    dofs +=
        "    - {name: d, min_rad: 0, max_rad: 1, open_rad: 0, max_velocity_rad_s: 1, "
        "max_acceleration_rad_s2: 1, max_step_rad: 0.01}\n";
  }
  EXPECT_EQ(error_of(minimal("", dofs)).key, "hand.dofs");
}

TEST(ConfigParser, InvalidYamlReportsTheLine) {
  const auto error = error_of("hand:\n  model: [unclosed\n");
  EXPECT_TRUE(error.key.empty());
  EXPECT_GT(error.line, 0);
  EXPECT_NE(error.problem.find("not valid YAML"), std::string::npos);
}

TEST(ConfigParser, MissingFileIsReported) {
  const auto result = firmware::load_config_file("/nonexistent/handctl.yaml");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.message(), "/nonexistent/handctl.yaml: cannot open the file");
}

TEST(ConfigParser, EmptyFileIsReported) {
  EXPECT_EQ(error_of("").problem, "the file is empty");
}

// Overlays (handsim's scenarios): keys laid over the file before validation.

TEST(ConfigOverlay, MappingsMergeKeyByKeyAndOtherValuesReplace) {
  const firmware::ConfigOverlay overlay{"hand: {close_torque_nm: 0.5}\nrt: {rate_hz: 250}\n",
                                        "scenario.yaml", ""};
  const firmware::ConfigResult result =
      firmware::parse_config(minimal(), "handctl.yaml", std::span(&overlay, 1));
  ASSERT_TRUE(result.ok()) << result.error.message();
  EXPECT_DOUBLE_EQ(result.config->close_torque_nm, 0.5);
  EXPECT_DOUBLE_EQ(result.config->max_close_torque_nm, 0.6);  // kept from the file
  EXPECT_EQ(result.config->hand_model, "barrett");
  ASSERT_EQ(result.config->dofs.size(), 1U);
  EXPECT_DOUBLE_EQ(result.config->rate_hz, 250.0);
}

TEST(ConfigOverlay, AnOverlayUnderARootKeyIsThatKeysValue) {
  const firmware::ConfigOverlay overlay{"name: x\ncontroller:\n  object: {mesh: flask}\n",
                                        "scenario.yaml", "controller"};
  const firmware::ConfigResult result =
      firmware::parse_config(minimal(), "handctl.yaml", std::span(&overlay, 1));
  ASSERT_TRUE(result.ok()) << result.error.message();
  EXPECT_EQ(result.config->object_mesh, "flask");
}

TEST(ConfigOverlay, AnErrorInAnOverlaidKeyNamesTheOverlayItsKeyAndLine) {
  const firmware::ConfigOverlay overlay{"name: x\ncontroller:\n  hand:\n    close_torque_nm: 0.9\n",
                                        "scenario.yaml", "controller"};
  const firmware::ConfigResult result =
      firmware::parse_config(minimal(), "handctl.yaml", std::span(&overlay, 1));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.source, "scenario.yaml");
  EXPECT_EQ(result.error.key, "controller.hand.close_torque_nm");
  EXPECT_EQ(result.error.line, 4);
  EXPECT_NE(result.error.problem.find("must not exceed hand.max_close_torque_nm"),
            std::string::npos);
}

TEST(ConfigOverlay, AnUnknownOverlaidKeyIsRejectedAsInTheFile) {
  const firmware::ConfigOverlay overlay{"watchdogs: {tracker_silnt_s: 1}\n", "scenario.yaml", ""};
  const firmware::ConfigResult result =
      firmware::parse_config(minimal(), "handctl.yaml", std::span(&overlay, 1));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.source, "scenario.yaml");
  EXPECT_EQ(result.error.key, "watchdogs.tracker_silnt_s");
  EXPECT_NE(result.error.problem.find("unknown key"), std::string::npos);
}

TEST(ConfigOverlay, AnUnknownKeyMergedIntoAMappingOfTheFileHasTheOverlaysLine) {
  const firmware::ConfigOverlay overlay{"name: x\ncontroller:\n  rt: {rate_hzz: 250}\n",
                                        "scenario.yaml", "controller"};
  const firmware::ConfigResult result = firmware::parse_config(
      minimal("rt:\n  rate_hz: 500\n"), "handctl.yaml", std::span(&overlay, 1));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.message(),
            "scenario.yaml:3: key 'controller.rt.rate_hzz': unknown key (known: rate_hz)");
}

TEST(ConfigOverlay, AnErrorInTheFileItselfStillNamesTheFile) {
  const firmware::ConfigOverlay overlay{"rt: {rate_hz: 250}\n", "scenario.yaml", ""};
  const firmware::ConfigResult result =
      firmware::parse_config(minimal("", "", "0.7"), "handctl.yaml", std::span(&overlay, 1));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error.source, "handctl.yaml");
  EXPECT_EQ(result.error.key, "hand.close_torque_nm");
}

}  // namespace
