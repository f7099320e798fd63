# handsim scenarios in lockstep (label scenario), the soak run (label soak:
# minutes of wall time) and the scenario file reader (unit).
hand_add_gtest(scenario_loader_tests
  SOURCES scenario_loader_test.cpp
  LIBRARIES sim_session)

# The HIL's scripted user reading handctl's log lines (unit).
hand_add_gtest(controller_log_view_tests
  SOURCES controller_log_view_test.cpp
  LIBRARIES sim_session)

hand_add_gtest(simulated_motor_hand_tests
  SOURCES simulated_motor_hand_test.cpp
  LIBRARIES sim_physics)

# handctl.yaml plus the scenario's overlay (short sessions, a few seconds).
hand_add_gtest(session_config_tests
  SOURCES session_config_test.cpp
  LIBRARIES sim_session
  LABELS integration
  TIMEOUT 120)

hand_add_gtest(scenario_tests
  SOURCES default_scenario_test.cpp scenario_files_test.cpp
  LIBRARIES sim_session
  LABELS scenario
  TIMEOUT 300)

# The soak's one-minute version on the real clock (about 70 s of wall time).
hand_add_gtest(scenario_realtime_soak_tests
  SOURCES realtime_soak_test.cpp
  LIBRARIES sim_session
  LABELS integration
  TIMEOUT 300
  RUN_SERIAL)

# One lockstep session per fault, judged by the bus analyser (label
# scenario, about 1 s of wall time per row).
hand_add_gtest(fault_matrix_tests
  SOURCES fault_matrix_test.cpp
  LIBRARIES sim_session
  LABELS scenario
  TIMEOUT 300
  RUN_SERIAL)
target_compile_definitions(fault_matrix_tests PRIVATE
  HAND_CONFIG_FILE="${PROJECT_SOURCE_DIR}/firmware/config/handctl.yaml")

hand_add_gtest(scenario_soak_tests
  SOURCES soak_test.cpp
  LIBRARIES sim_session
  LABELS soak
  TIMEOUT 1800)

# A few seconds of the default session on the real clock (threads, wall time).
hand_add_gtest(scenario_realtime_tests
  SOURCES realtime_session_test.cpp
  LIBRARIES sim_session
  LABELS integration
  TIMEOUT 120)

# Issue 16 §3's human-like scripted user: the minimum-jerk profile, the
# reach's draws and noise, the task figures (unit).
hand_add_gtest(human_user_unit_tests
  SOURCES minimum_jerk_test.cpp human_reach_test.cpp task_figures_test.cpp
  LIBRARIES sim_session)

# The same user in lockstep sessions (a hold; a slip and its retry) and
# `handsim tasks` (its command line, JSON, determinism); about 55 s of test
# time together (30 s with ctest -j2).
hand_add_gtest(human_user_session_tests
  SOURCES human_user_session_test.cpp
  LIBRARIES sim_session
  LABELS scenario
  TIMEOUT 300)
hand_add_gtest(tasks_command_tests
  SOURCES tasks_command_test.cpp
  LIBRARIES handsim_tasks sim_session nlohmann_json::nlohmann_json
  LABELS scenario
  TIMEOUT 300)
