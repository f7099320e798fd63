# Build-rule tests: the dependency rules of DESIGN.md §3 hold because each
# target sees only the include directories of what it may depend on. Each
# probe is a target that must fail to compile; the test builds it and passes
# only on the expected "No such file" error.
function(hand_include_rule_probe name source library forbidden_header)
  add_executable(${name} EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${library})
  add_test(NAME include_rules.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  set_tests_properties(include_rules.${name} PROPERTIES
    LABELS "build"
    PASS_REGULAR_EXPRESSION "${forbidden_header}: No such file")
endfunction()

hand_include_rule_probe(planner_cannot_include_drivers planner_includes_drivers.cpp planner
                        "drivers/linux/posix_clock.hpp")
hand_include_rule_probe(hal_cannot_include_planner hal_includes_planner.cpp hal
                        "planner/core/pose.hpp")
hand_include_rule_probe(drivers_cannot_include_planner drivers_includes_planner.cpp drivers
                        "planner/core/pose.hpp")
hand_include_rule_probe(sim_devices_cannot_include_planner sim_devices_includes_planner.cpp
                        sim_devices "planner/core/pose.hpp")
hand_include_rule_probe(planner_yaml_cannot_include_firmware planner_yaml_includes_firmware.cpp
                        planner_yaml "firmware/config_parser.hpp")
