# handsim: the simulated interactive grasping session (the main job). It
# counts what the RT cycle allocates after arming for its report.
add_executable(handsim handsim_main.cpp)
target_link_libraries(handsim PRIVATE sim_session hand_cli hand_allocation_counter hand_warnings)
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
