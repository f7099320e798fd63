# drivers/: Linux implementations of hal/ and the device protocols above them.
# May depend on hal/ only.
add_library(drivers STATIC
  src/posix_clock.cpp
  src/cannelloni_udp_can_bus.cpp
  src/barrett/conversions.cpp
  src/barrett/frame_codec.cpp
  src/barrett/hand_link.cpp
  src/barrett/hand_setup.cpp
  src/barrett/properties.cpp
  src/flock/commands.cpp
  src/flock/flock_tracker.cpp
  src/flock/pose_conversion.cpp
  src/flock/record_parser.cpp
  src/linux/evdev_command_input.cpp
  src/linux/evdev_event_reader.cpp
  src/linux/evdev_posture_channel.cpp
  src/linux/socketcan_bus.cpp
  src/linux/socketcan_error_frames.cpp
  src/linux/termios_serial_port.cpp
  src/linux/text_command_input.cpp)
target_include_directories(drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(drivers PUBLIC hal PRIVATE hand_warnings)
