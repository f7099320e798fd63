cmake_minimum_required(VERSION 3.25)
project(interactive_grasping_hand VERSION 0.1.0 LANGUAGES CXX)

# Top level: one target (or a few) per folder; each target exposes only its own
# include directory, so the dependency rules of DESIGN.md §3 are enforced by the
# build (a planner source cannot even find a drivers header).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(HAND_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(HAND_BUILD_TESTS "Build the tests" ON)
option(HAND_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(HAND_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
set(HAND_SANITIZERS "" CACHE STRING "Sanitizers to enable, e.g. address,undefined or thread")

# Unity builds (sources of a target compiled in batches) for the builds CI
# makes only to test: the sanitizer, fuzz and cross presets. They parse the
# common headers (Eigen, GoogleTest, the standard library: about 2 s of each
# file's 3-5 s) once per batch instead of once per file. The host preset keeps
# one file per compile, so every file still compiles on its own and
# clang-tidy reads a per-file compile database. Names at namespace scope must
# therefore be unique within a target, anonymous namespaces included.
option(HAND_UNITY_BUILD "Compile each target's sources in unity batches (CI's test-only builds)" OFF)
if(HAND_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 12)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/HandWarnings.cmake)
include(cmake/HandDependencies.cmake)

# Where the hand and object models live, for binaries run from the build tree
# and for tests; installed binaries use /usr/share/handctl.
set(HAND_DATA_DIR ${CMAKE_SOURCE_DIR}/models)
set(HAND_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared)

add_subdirectory(hal)
add_subdirectory(cli)
add_subdirectory(drivers)
add_subdirectory(planner)
add_subdirectory(firmware)
add_subdirectory(sim)

if(HAND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/HandPackaging.cmake)
