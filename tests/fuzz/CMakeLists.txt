# Fuzz targets for the device parsers. libFuzzer binaries need clang and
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
endif()

hand_add_gtest(fuzz_entry_points_tests
  SOURCES fuzz_entry_points_test.cpp flock_parser_fuzz.cpp barrett_frame_fuzz.cpp
  LIBRARIES drivers)
target_compile_definitions(fuzz_entry_points_tests PRIVATE HAND_FUZZ_NO_ENTRY_POINT)
