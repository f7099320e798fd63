# tests/: unit, integration, scenario and HIL tests, fuzz targets, benchmarks.
# One folder per tested part; each calls hand_add_gtest().
#
# Labels: unit (fast, pure, also run under qemu for cross builds), integration,
# threads (run under TSan), scenario, hil (needs qemu-system), bench, fuzz.

# hand_add_gtest(<name> SOURCES ... LIBRARIES ... [LABELS ...] [TIMEOUT s])
# hand_add_gtest(<name> SOURCES ... [LIBRARIES ...] [LABELS ...] [TIMEOUT s]
#                [RUN_SERIAL]): RUN_SERIAL for tests on the real clock that
# must not share the 2 cores with other tests (ctest -j2 runs them alone).
function(hand_add_gtest name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} hand_test_support GTest::gtest
                                        GTest::gmock GTest::gtest_main hand_warnings)
  target_compile_definitions(${name} PRIVATE
    HAND_DATA_DIR="${HAND_DATA_DIR}" HAND_SHARED_DIR="${HAND_SHARED_DIR}")
  # PRE_TEST discovery: cross builds list tests under qemu at test time, not
  # at build time.
  set(serial FALSE)
  if(ARG_RUN_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} RUN_SERIAL ${serial})
endfunction()

# hand_add_fuzzer(<name> SOURCES ... LIBRARIES ... [SEEDS <folder>]
#                 [TIMEOUT_S <per-input limit, default 10>] [ENVIRONMENT VAR=value ...])
# A libFuzzer target, built only in the host-fuzz preset (HAND_BUILD_FUZZERS,
# clang). Its test fuzzes for a bounded 20 s (label fuzz); new inputs and any
# crash reproducer go to the build tree, never into the SEEDS folder.
if(HAND_BUILD_FUZZERS)
  add_custom_target(hand_fuzzers)
endif()
function(hand_add_fuzzer name)
  if(NOT HAND_BUILD_FUZZERS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "SEEDS;TIMEOUT_S" "SOURCES;LIBRARIES;ENVIRONMENT" ${ARGN})
  if(NOT ARG_TIMEOUT_S)
    set(ARG_TIMEOUT_S 10)
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "hand_add_fuzzer(${name}): no SOURCES given")
  endif()
  add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} hand_warnings)
  target_compile_definitions(${name} PRIVATE
    HAND_DATA_DIR="${HAND_DATA_DIR}" HAND_SHARED_DIR="${HAND_SHARED_DIR}")
  add_dependencies(hand_fuzzers ${name})

  set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}.corpus)
  file(MAKE_DIRECTORY ${work_corpus})
  set(corpora ${work_corpus})
  if(ARG_SEEDS)
    list(APPEND corpora ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SEEDS})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${name} -max_total_time=20 -timeout=${ARG_TIMEOUT_S} -rss_limit_mb=2048
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}. ${corpora})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 90)
  if(ARG_ENVIRONMENT)
    set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
endfunction()

add_subdirectory(support)

file(GLOB test_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${test_folders})
  get_filename_component(folder_name ${folder} NAME)
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt AND NOT folder_name STREQUAL "support")
    add_subdirectory(${folder})
  endif()
endforeach()
