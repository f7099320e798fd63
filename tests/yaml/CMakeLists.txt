# planner/yaml: the checked YAML reader (getters, error format, pose syntax).
hand_add_gtest(yaml_reader_tests
  SOURCES checked_yaml_test.cpp
  LIBRARIES planner_yaml)
