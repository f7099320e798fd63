# Fuzz targets for the parsers of bytes from outside: the tracker's records,
# the hand's CAN frames, cannelloni datagrams, SocketCAN error frames, the
# text and evdev command inputs, the evdev posture channel, handctl's configuration, handsim's
# scenarios, hand descriptions, URDF files, mesh files and grasp-tool's
# contacts JSON. libFuzzer binaries need clang and
# HAND_BUILD_FUZZERS (the ci helper's hand_add_fuzzer); the same bodies also
# run under any compiler as a unit test on seeded random inputs.
if(COMMAND hand_add_fuzzer)
  hand_add_fuzzer(flock_parser_fuzzer
    SOURCES flock_parser_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/flock_parser)
  hand_add_fuzzer(barrett_frame_fuzzer
    SOURCES barrett_frame_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/barrett_frame)
  hand_add_fuzzer(cannelloni_datagram_fuzzer
    SOURCES cannelloni_datagram_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/cannelloni_datagram)
  hand_add_fuzzer(can_error_frame_fuzzer
    SOURCES can_error_frame_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/can_error_frame)
  hand_add_fuzzer(text_command_fuzzer
    SOURCES text_command_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/text_command)
  hand_add_fuzzer(evdev_command_fuzzer
    SOURCES evdev_command_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/evdev_command)
  hand_add_fuzzer(evdev_posture_fuzzer
    SOURCES evdev_posture_fuzz.cpp
    LIBRARIES drivers
    SEEDS seeds/evdev_posture)
  hand_add_fuzzer(controller_config_fuzzer
    SOURCES controller_config_fuzz.cpp
    LIBRARIES firmware_config
    SEEDS seeds/controller_config)
  hand_add_fuzzer(hand_description_fuzzer
    SOURCES hand_description_fuzz.cpp
    LIBRARIES planner_models
    SEEDS seeds/hand_description)
  # Each input forks a child that reads the file first (mesh_loader.cpp), so
  # this target runs at about 15 inputs per second. Assimp leaks on some
  # malformed files (1.4 kB per file, at load time only, not ours to fix):
  # leak detection is off for it. A hang is the child's 20 s limit.
  hand_add_fuzzer(urdf_fuzzer
    SOURCES urdf_fuzz.cpp
    LIBRARIES planner_models
    SEEDS seeds/urdf
    # urdfdom 3.0 leaks about 2 kB on a URDF whose joints form a cycle (it
    # then refuses it; seed urdfdom_leak_joint_cycle.urdf): not ours to fix.
    ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
  hand_add_fuzzer(mesh_file_fuzzer
    SOURCES mesh_file_fuzz.cpp
    LIBRARIES planner_models
    SEEDS seeds/mesh_file
    TIMEOUT_S 30
    ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
  hand_add_fuzzer(scenario_fuzzer
    SOURCES scenario_fuzz.cpp
    LIBRARIES sim_scenario
    SEEDS seeds/scenario)
  hand_add_fuzzer(controller_log_view_fuzzer
    SOURCES controller_log_view_fuzz.cpp
    LIBRARIES sim_log_view
    SEEDS seeds/controller_log_view)
  hand_add_fuzzer(contacts_json_fuzzer
    SOURCES contacts_json_fuzz.cpp
    LIBRARIES planner_quality
    SEEDS seeds/contacts_json)
endif()

hand_add_gtest(fuzz_entry_points_tests
  SOURCES fuzz_entry_points_test.cpp flock_parser_fuzz.cpp barrett_frame_fuzz.cpp
    cannelloni_datagram_fuzz.cpp can_error_frame_fuzz.cpp text_command_fuzz.cpp
    contacts_json_fuzz.cpp evdev_command_fuzz.cpp evdev_posture_fuzz.cpp controller_config_fuzz.cpp
    hand_description_fuzz.cpp mesh_file_fuzz.cpp scenario_fuzz.cpp urdf_fuzz.cpp
    controller_log_view_fuzz.cpp
  LIBRARIES drivers planner_quality firmware_config planner_models sim_scenario sim_log_view)
target_compile_definitions(fuzz_entry_points_tests PRIVATE HAND_FUZZ_NO_ENTRY_POINT
  HAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
