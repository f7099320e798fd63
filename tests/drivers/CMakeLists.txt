hand_add_gtest(drivers_tests
  SOURCES posix_clock_test.cpp
          barrett_frame_codec_test.cpp
          barrett_hand_link_test.cpp
          barrett_hand_setup_test.cpp
          flock_parser_test.cpp
          command_input_test.cpp
          socketcan_bus_test.cpp
          termios_serial_port_test.cpp
  LIBRARIES drivers)
