# sim/: simulated devices behind the hal/ interfaces, the hand/object physics,
# the scripted user, the scenario runner and the simulation composition root
# handsim.
add_library(sim STATIC
  src/barrett_hand_emulator.cpp
  src/barrett_puck_protocol.cpp
  src/device_stepping_clock.cpp
  src/flock_record_encoder.cpp
  src/flock_tracker_simulator.cpp
  src/pty_serial_port.cpp
  src/puck_joint_model.cpp
  src/scripted_command_input.cpp
  src/serial_pipe.cpp
  src/simulated_clock.cpp
  src/virtual_can_bus.cpp)
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The devices need hal only.
target_link_libraries(sim PUBLIC hal Boost::headers PRIVATE hand_warnings)

# The scenario runner: the real firmware and planner wired to the devices.
add_library(sim_runner STATIC
  src/barrett_hand_rig.cpp
  src/controller_log_view.cpp
  src/dof_contact_physics.cpp
  src/motor_hand_rig.cpp
  src/pucks_scenario.cpp
  src/session_devices.cpp
  src/session_parts.cpp
  src/simulated_hand_rig.cpp
  src/simulated_motor_actuator.cpp
  src/simulated_motor_hand.cpp
  src/hand_object_physics.cpp
  src/replay_writer.cpp
  src/scenario_loader.cpp
  src/scene_export.cpp
  src/scripted_user.cpp
  src/session_config.cpp
  src/session_report.cpp
  src/session_runner.cpp
  src/session_time.cpp
  src/text_file_follower.cpp
  src/uinput_button.cpp)
target_include_directories(sim_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# handsim's default configuration: the shipped one of the source tree.
target_compile_definitions(sim_runner PRIVATE
  HAND_SOURCE_CONFIG="${PROJECT_SOURCE_DIR}/firmware/config/handctl.yaml")
target_link_libraries(sim_runner
  PUBLIC sim firmware drivers planner_online planner_closing planner_models
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json hand_warnings)

add_subdirectory(allocation_counter)

# handsim counts what the RT cycle allocates after arming for its report.
add_executable(handsim src/handsim_main.cpp)
target_link_libraries(handsim PRIVATE sim_runner hand_allocation_counter hand_warnings)
install(TARGETS handsim RUNTIME DESTINATION bin COMPONENT tools)
