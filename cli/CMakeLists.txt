# cli/: the command line of every binary (handctl, grasp-tool, handsim,
# handsim-pucks): CLI11 with our exit codes, usage lines and validators.
add_library(hand_cli STATIC src/command_line.cpp src/help_formatter.cpp src/validators.cpp)
target_include_directories(hand_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hand_cli PUBLIC CLI11::CLI11 PRIVATE hand_warnings)
