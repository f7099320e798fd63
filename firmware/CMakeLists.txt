# firmware/: the controller (lifecycle, RT loop, interaction state machine,
# safety envelope, configuration) and the hardware composition root handctl.
add_library(firmware INTERFACE)
target_include_directories(firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(firmware INTERFACE hal drivers planner)

add_executable(handctl
  src/handctl_main.cpp
  src/tools/can_connection.cpp
  src/tools/can_probe.cpp
  src/tools/command_line.cpp
  src/tools/hand_command.cpp
  src/tools/tracker_echo.cpp)
target_include_directories(handctl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(handctl PRIVATE firmware hand_warnings)
install(TARGETS handctl RUNTIME DESTINATION bin COMPONENT controller)
