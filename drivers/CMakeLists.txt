# drivers/: Linux implementations of hal/ and the device protocols above them.
# May depend on hal/ only.
add_library(drivers STATIC
  src/posix_clock.cpp)
target_include_directories(drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(drivers PUBLIC hal PRIVATE hand_warnings)
