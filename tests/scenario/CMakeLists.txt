# handsim scenarios in lockstep (label scenario) and the scenario file reader (unit).
hand_add_gtest(scenario_loader_tests
  SOURCES scenario_loader_test.cpp
  LIBRARIES sim_runner)

hand_add_gtest(scenario_tests
  SOURCES default_scenario_test.cpp
  LIBRARIES sim_runner
  LABELS scenario
  TIMEOUT 300)
