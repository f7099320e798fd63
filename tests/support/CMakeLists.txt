# Test helpers shared by every test binary: the allocation counter (built in
# sim/allocation_counter, shared with handsim) and header-only helpers. An
# object library's objects reach only targets that link it directly, hence
# TARGET_OBJECTS for the test binaries that link this interface.
add_library(hand_test_support INTERFACE)
target_include_directories(hand_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(hand_test_support
  INTERFACE $<TARGET_PROPERTY:hand_allocation_counter,INTERFACE_INCLUDE_DIRECTORIES>)
target_sources(hand_test_support INTERFACE $<TARGET_OBJECTS:hand_allocation_counter>)
