# planner/: pure computation (models, quality, search, closing, on-line
# planner) and the checked YAML reader every layer uses (planner/yaml).
# Depends on Eigen, ODE, Qhull and friends; never on drivers/ and it starts
# no threads of its own. One sub-library per capability; `planner` is
# the umbrella target the firmware and the tools link.
add_library(planner INTERFACE)

foreach(part core yaml models quality search closing online)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
    target_link_libraries(planner INTERFACE planner_${part})
  endif()
endforeach()

# The HTML reports' page and data (handsim's and handctl's session reports,
# grasp-tool's plan report): here, below firmware/ and sim/, so every layer
# that writes one links it.
add_subdirectory(report)
add_subdirectory(tool)
