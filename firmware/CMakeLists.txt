# firmware/: the controller (lifecycle, RT loop, interaction state machine,
# safety envelope, configuration) and the hardware composition root handctl.
# The configuration reader on its own (and the interaction states' names,
# which the readers of handctl's log need): what it needs is the YAML reader
# and headers, so the fuzz preset (clang) builds it without the planner.
add_library(firmware_config STATIC
  src/config_parser.cpp
  src/controller_config.cpp
  src/interaction_state.cpp
  src/key_names.cpp)
target_include_directories(firmware_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/planner/online/include)
target_link_libraries(firmware_config
  PUBLIC hal planner_core planner_yaml
  PRIVATE yaml-cpp hand_warnings)

add_library(firmware STATIC
  src/barrett_hand_actuator.cpp
  src/control_loop.cpp
  src/controller_assembly.cpp
  src/controller_planner.cpp
  src/controller_report.cpp
  src/controller_session.cpp
  src/duration_histogram.cpp
  src/handctl_report.cpp
  src/handctl_run.cpp
  src/interaction.cpp
  src/lifecycle.cpp
  src/log_format.cpp
  src/logger_thread.cpp
  src/periodic_driver.cpp
  src/posture_channel.cpp
  src/realtime_setup.cpp
  src/recording_report.cpp
  src/safety_envelope.cpp
  src/session_recording.cpp
  src/solution_selection.cpp
  src/thread_table_executor.cpp
  src/wrist_filter.cpp
  src/tools/can_connection.cpp
  src/tools/can_probe.cpp
  src/tools/hand_command.cpp
  src/wrist_frame.cpp)
target_include_directories(firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(firmware
  PUBLIC firmware_config hal drivers planner_core planner_yaml planner_models planner_online
         planner_closing planner_report Boost::headers
         Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE hand_cli yaml-cpp hand_warnings)

add_executable(handctl
  src/handctl_main.cpp
  src/tools/can_tools.cpp
  src/tools/latency.cpp
  src/tools/tracker_echo.cpp)
target_include_directories(handctl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The malloc-counting interposer (sim/allocation_counter): counting is
# opt-in (handctl run --count-allocations), the interposition always linked.
target_link_libraries(handctl PRIVATE firmware hand_cli hand_allocation_counter hand_warnings)
install(TARGETS handctl RUNTIME DESTINATION bin COMPONENT controller)
