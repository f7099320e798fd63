# tests/: unit, integration, scenario and HIL tests, fuzz targets, benchmarks.
# One folder per tested part; each calls hand_add_gtest().
#
# Labels: unit (fast, pure, also run under qemu for cross builds), integration,
# threads (run under TSan), scenario, hil (needs qemu-system), bench, fuzz.

# hand_add_gtest(<name> SOURCES ... LIBRARIES ... [LABELS ...] [TIMEOUT s])
function(hand_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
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
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

add_subdirectory(support)

file(GLOB test_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${test_folders})
  get_filename_component(folder_name ${folder} NAME)
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt AND NOT folder_name STREQUAL "support")
    add_subdirectory(${folder})
  endif()
endforeach()
