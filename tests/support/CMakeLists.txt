# Test helpers shared by every test binary: the allocation counter. An OBJECT
# library, so its malloc interposition is always linked in.
add_library(hand_test_support OBJECT src/allocation_counter.cpp)
target_include_directories(hand_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hand_test_support PRIVATE hand_warnings)
if(HAND_SANITIZERS)
  target_compile_definitions(hand_test_support PRIVATE HAND_SANITIZER_ALLOCATOR=1)
endif()
