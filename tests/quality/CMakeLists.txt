# Grasp quality: contact models, fast vs Qhull epsilon, closure, the JSON
# reader and the grasp-tool quality command; benchmarks (not ctest tests).
hand_add_gtest(quality_tests
  SOURCES contact_wrenches_test.cpp analytic_epsilon_test.cpp fast_vs_qhull_test.cpp
          quality_properties_test.cpp degenerate_input_test.cpp allocation_test.cpp
  LIBRARIES planner_quality
  LABELS unit)
