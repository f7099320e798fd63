# planner_quality: contact models, grasp wrench spaces and the Ferrari-Canny
# metrics (fast exact epsilon on fixed memory, and a Qhull reference).
add_library(planner_quality STATIC
  src/contact_wrenches.cpp
  src/friction_table.cpp
  src/expanding_polytope.cpp
  src/qhull_quality.cpp
  src/minkowski.cpp
  src/grasp_quality.cpp
  src/contacts_json.cpp
  src/quality_bench.cpp
  src/nonnegative_least_squares.cpp)
target_include_directories(planner_quality PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_quality
  PUBLIC planner_core Eigen3::Eigen
  PRIVATE Qhull::qhull_r nlohmann_json::nlohmann_json hand_warnings)
# Compiled alone in unity builds too: batched with the Eigen-heavy sources,
# GCC's inlining of nlohmann::json gives a false -Wnull-dereference.
set_source_files_properties(src/contacts_json.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
