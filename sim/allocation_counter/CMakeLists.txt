# The malloc-counting interposer shared by handsim and every test binary. An
# OBJECT library, so its malloc interposition is always linked in (a static
# archive member nobody references would be dropped).
add_library(hand_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(hand_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hand_allocation_counter PRIVATE hand_warnings)
if(HAND_SANITIZERS)
  target_compile_definitions(hand_allocation_counter PRIVATE HAND_SANITIZER_ALLOCATOR=1)
endif()
