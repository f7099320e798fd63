hand_add_gtest(models_tests
  SOURCES
    barrett_kinematics_test.cpp
    hand_model_test.cpp
    mesh_test.cpp
    object_set_test.cpp
    signed_distance_field_test.cpp
    collision_world_test.cpp
    bad_input_test.cpp
  LIBRARIES planner_models)

