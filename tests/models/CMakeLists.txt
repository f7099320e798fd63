hand_add_gtest(models_tests
  SOURCES
    barrett_kinematics_test.cpp
    hand_model_test.cpp
    mesh_test.cpp
    read_in_child_test.cpp
    mesh_containment_test.cpp
    convex_penetration_test.cpp
    convex_hull_test.cpp
    hull_colliders_test.cpp
    object_set_test.cpp
    signed_distance_field_test.cpp
    obstacle_distance_field_test.cpp
    collision_world_test.cpp
    third_party_urdf_test.cpp
    other_hands_test.cpp
    other_hands_kinematics_test.cpp
    bad_input_test.cpp
    finger_drive_test.cpp
    models_directory_test.cpp
    ode_global_lock_test.cpp
  LIBRARIES planner_models)


if(HAND_BUILD_BENCHMARKS)
  add_executable(models_bench models_bench.cpp)
  set_target_properties(models_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(models_bench PRIVATE planner_models benchmark::benchmark hand_warnings)
  # The header-only random postures, not the allocation counter.
  target_include_directories(models_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
  # The BH8-282 mesh-hand benchmark reads ../shared/models in place.
  target_compile_definitions(models_bench PRIVATE HAND_SHARED_DIR="${HAND_SHARED_DIR}")
  # Quick smoke run (not a timing gate): the benchmarks execute and exit 0.
  add_test(NAME models_bench_smoke
           COMMAND models_bench --benchmark_min_time=0.01 --benchmark_filter=Barrett|SdfDist)
  set_tests_properties(models_bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
