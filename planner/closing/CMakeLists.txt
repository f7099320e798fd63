# planner_closing: stage 2 of the planner: closing checks (approach to
# contact, finger closing with breakaway), contacts from ODE, exact quality,
# and the physics lift test.
add_library(planner_closing STATIC
  src/clearance_field.cpp
  src/grasp_check.cpp
  src/grasp_contacts.cpp
  src/hand_closer.cpp
  src/lift_test.cpp
  src/lift_contact_surface.cpp
  src/link_surface_samples.cpp
  src/posture_validity.cpp
  src/weight_support.cpp)
target_include_directories(planner_closing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_closing
  PUBLIC planner_core planner_models planner_quality
  PRIVATE hand_warnings)
