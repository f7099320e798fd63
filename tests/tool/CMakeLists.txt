# grasp-tool bench: a smoke run with small counts that checks the JSON shape
# (every figure a number, or null and named in "missing"). Label bench.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME grasp_tool_bench_quick_json
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.py
                   $<TARGET_FILE:grasp-tool>)
  set_tests_properties(grasp_tool_bench_quick_json PROPERTIES LABELS bench TIMEOUT 600)
endif()

# grasp-tool plan --deterministic: byte-identical JSON from two runs, and the
# link poses rebuilt from its joint values over the URDF (forward kinematics
# in the script, not the planner's) match its link poses. The Barrett
# (breakaway) with the lift test, the DLR hand (URDF mimic joints).
if(Python3_Interpreter_FOUND AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME grasp_tool_plan_deterministic_barrett
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_plan_json.py
                   $<TARGET_FILE:grasp-tool> barrett
                   ${HAND_DATA_DIR}/hands/barrett/barrett.urdf mug 0,-1,0.5
                   --lift-test)
  add_test(NAME grasp_tool_plan_deterministic_dlr
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_plan_json.py
                   $<TARGET_FILE:grasp-tool> dlr ${HAND_DATA_DIR}/hands/dlr/dlr.urdf
                   cylinder 1,0,0)
  set_tests_properties(grasp_tool_plan_deterministic_barrett grasp_tool_plan_deterministic_dlr
                       PROPERTIES LABELS integration TIMEOUT 600)
endif()
