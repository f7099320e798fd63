# sim/: simulated devices behind the hal/ interfaces, the scenario runner and
# the simulation composition root handsim.
add_library(sim INTERFACE)
target_include_directories(sim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim INTERFACE hal planner firmware)

add_executable(handsim src/handsim_main.cpp)
target_link_libraries(handsim PRIVATE sim hand_warnings)
install(TARGETS handsim RUNTIME DESTINATION bin COMPONENT tools)
