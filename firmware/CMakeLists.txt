# firmware/: the controller (lifecycle, RT loop, interaction state machine,
# safety envelope, configuration) and the hardware composition root handctl.
add_library(firmware STATIC
  src/barrett_hand_actuator.cpp
  src/config_parser.cpp
  src/control_loop.cpp
  src/controller_config.cpp
  src/duration_histogram.cpp
  src/interaction.cpp
  src/lifecycle.cpp
  src/log_format.cpp
  src/periodic_driver.cpp
  src/realtime_setup.cpp
  src/safety_envelope.cpp
  src/solution_selection.cpp
  src/wrist_frame.cpp)
target_include_directories(firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(firmware
  PUBLIC hal drivers planner_core planner_online Boost::headers Threads::Threads
  PRIVATE yaml-cpp hand_warnings)

add_executable(handctl src/handctl_main.cpp)
target_link_libraries(handctl PRIVATE firmware hand_warnings)
install(TARGETS handctl RUNTIME DESTINATION bin COMPONENT controller)
