# sim/: simulated devices behind the hal/ interfaces, the scenario runner and
# the simulation composition root handsim.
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
# planner and firmware join when the scenario runner lands; the devices need hal only.
target_link_libraries(sim PUBLIC hal Boost::headers PRIVATE hand_warnings)

add_executable(handsim src/handsim_main.cpp)
target_link_libraries(handsim PRIVATE sim hand_warnings)
install(TARGETS handsim RUNTIME DESTINATION bin COMPONENT tools)
