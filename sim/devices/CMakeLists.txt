# The simulated devices behind the hal/ interfaces; they need hal only.
add_library(sim_devices STATIC
  src/barrett_hand_emulator.cpp
  src/barrett_motion_audit.cpp
  src/barrett_puck_protocol.cpp
  src/device_stepping_clock.cpp
  src/flock_record_encoder.cpp
  src/flock_tracker_simulator.cpp
  src/pty_serial_port.cpp
  src/puck_joint_model.cpp
  src/scripted_command_input.cpp
  src/scripted_posture_channel.cpp
  src/serial_pipe.cpp
  src/simulated_clock.cpp
  src/uart_misread.cpp
  src/uinput_button.cpp
  src/virtual_can_bus.cpp)
target_include_directories(sim_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_devices PUBLIC hal Boost::headers PRIVATE hand_warnings)
