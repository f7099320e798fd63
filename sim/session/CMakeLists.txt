# A whole handsim session: the scenario and its scripted user, the hand rig
# (devices + physics), and the runner that wires the real controller assembly
# to them, with its report, replay and scene export.
# The scenario reader on its own (the YAML reader and scenario.hpp), so the
# fuzz preset (clang) builds it without the planner.
add_library(sim_scenario STATIC src/scenario_loader.cpp)
target_include_directories(sim_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/sim/devices/include)
target_link_libraries(sim_scenario PUBLIC planner_yaml PRIVATE yaml-cpp hand_warnings)

# The HIL's reader of handctl's log lines on its own, for the same reason.
add_library(sim_log_view STATIC src/controller_log_view.cpp)
target_include_directories(sim_log_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_log_view PUBLIC firmware_config planner_core PRIVATE hand_warnings)

# The bus analyser's limits from a configuration, for the rig and the
# envelope property test (which needs no planner).
add_library(sim_audit_limits STATIC src/barrett_audit_limits.cpp)
target_include_directories(sim_audit_limits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_audit_limits PUBLIC firmware_config sim_devices PRIVATE hand_warnings)

add_library(sim_session STATIC
  src/barrett_hand_rig.cpp
  src/html_report.cpp
  src/human_reach.cpp
  src/minimum_jerk.cpp
  src/motor_hand_rig.cpp
  src/pucks_scenario.cpp
  src/replay_writer.cpp
  src/scene_export.cpp
  src/scripted_user.cpp
  src/scripted_user_human.cpp
  src/session_config.cpp
  src/session_devices.cpp
  src/session_monitor.cpp
  src/session_parts.cpp
  src/session_report.cpp
  src/session_runner.cpp
  src/session_time.cpp
  src/simulated_hand_rig.cpp
  src/task_completion.cpp
  src/task_figures.cpp
  src/task_report.cpp
  src/text_file_follower.cpp)
target_include_directories(sim_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# handsim's default configuration: the shipped one of the source tree.
target_compile_definitions(sim_session PRIVATE
  HAND_SOURCE_CONFIG="${PROJECT_SOURCE_DIR}/firmware/config/handctl.yaml")
target_link_libraries(sim_session
  PUBLIC sim_scenario sim_log_view sim_audit_limits sim_devices sim_physics firmware drivers planner_online
         planner_closing
         planner_models planner_yaml
  PRIVATE planner_report yaml-cpp nlohmann_json::nlohmann_json hand_warnings)
