// handsim's controller configuration: handctl's file with the scenario's
// keys laid over it, validated by the controller's own parser, so a bad
// scenario key is named as handctl would name it, with the scenario's file.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "sim/scenario_loader.hpp"
#include "sim/session_runner.hpp"

namespace {

sim::SessionOptions short_session(const std::string& yaml) {
  sim::SessionOptions options;
  options.scenario = sim::parse_scenario(yaml, "overlay.yaml");
  return options;
}

TEST(SessionConfig, TheScenariosControllerKeysChangeTheController) {
  sim::SessionOptions options = short_session(
      "object: cylinder\nduration_s: 1\nuser: {lift: false}\n"
      "controller: {rt: {rate_hz: 250}}\n");
  const sim::SessionResult result = sim::run_lockstep_session(options);
  EXPECT_DOUBLE_EQ(result.rate_hz, 250.0);
  EXPECT_NEAR(static_cast<double>(result.cycles), 250.0 * result.simulated_s, 2.0);
  EXPECT_EQ(result.hand, "barrett");  // handctl.yaml's hand.model
}

TEST(SessionConfig, ABadControllerKeyNamesTheScenarioFileAndTheKey) {
  sim::SessionOptions options =
      short_session("duration_s: 1\ncontroller:\n  hand:\n    close_torque_nm: 5\n");
  try {
    (void)sim::run_lockstep_session(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("overlay.yaml:4: key 'controller.hand.close_torque_nm'"),
              std::string::npos)
        << message;
  }
}

TEST(SessionConfig, AMissingConfigurationFileIsNamed) {
  sim::SessionOptions options = short_session("duration_s: 1\n");
  options.config_path = "/nonexistent/handctl.yaml";
  try {
    (void)sim::run_lockstep_session(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/handctl.yaml"), std::string::npos);
  }
}

}  // namespace
