# The hand touching the object (ODE contacts through planner_models) and the
# simulated motors of the hands without a CAN model, behind the firmware's
# HandActuator port.
add_library(sim_physics STATIC
  src/dof_contact_physics.cpp
  src/hand_object_physics.cpp
  src/simulated_motor_actuator.cpp
  src/simulated_motor_hand.cpp)
target_include_directories(sim_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_physics PUBLIC sim_devices firmware planner_models
                      PRIVATE hand_warnings)
