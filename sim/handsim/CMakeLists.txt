# handsim: the simulated interactive grasping session (the main job). It
# counts what the RT cycle allocates after arming for its report.
# `handsim tasks` on its own, so its tests call it without the executable.
add_library(handsim_tasks STATIC tasks_command.cpp)
target_include_directories(handsim_tasks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handsim_tasks PUBLIC hand_cli PRIVATE sim_session hand_warnings)

add_executable(handsim handsim_main.cpp)
target_link_libraries(handsim PRIVATE sim_session handsim_tasks hand_cli hand_allocation_counter
                      hand_warnings)
install(TARGETS handsim RUNTIME DESTINATION bin COMPONENT tools)

# handsim-pucks, the HIL's puck emulator and tracker simulator as a process of
# their own on a SocketCAN interface (tests/hil); host builds only, not
# installed. sim_session: a scenario's scripted user and handsim's object
# physics (--scenario).
if(NOT (CMAKE_CROSSCOMPILING OR HAND_SANITIZERS OR HAND_BUILD_FUZZERS))
  add_executable(handsim-pucks handsim_pucks_main.cpp)
  target_link_libraries(handsim-pucks PRIVATE sim_session hand_cli drivers nlohmann_json::nlohmann_json
                        hand_warnings)
endif()
