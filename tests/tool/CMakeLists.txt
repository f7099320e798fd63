# grasp-tool bench: a smoke run with small counts that checks the JSON shape
# (every figure a number, or null and named in "missing"). Label bench.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME grasp_tool_bench_quick_json
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.py
                   $<TARGET_FILE:grasp-tool>)
  set_tests_properties(grasp_tool_bench_quick_json PROPERTIES LABELS bench TIMEOUT 600)
endif()
