# planner_models: hand models (URDF + YAML hand description, couplings,
# eigengrasps, virtual contacts, forward kinematics), object models (meshes,
# primitives, mass properties, the built-in object set), the signed-distance
# field and the ODE collision world.
find_package(tinyxml2 REQUIRED)
add_library(planner_models STATIC
  src/triangle_mesh.cpp
  src/primitives.cpp
  src/mesh_loader.cpp
  src/read_in_child.cpp
  src/mass_properties.cpp
  src/object_model.cpp
  src/object_set.cpp
  src/hand_model.cpp
  src/hand_loader.cpp
  src/package_path.cpp
  src/models_directory.cpp
  src/signed_distance_field.cpp
  src/mesh_distance.cpp
  src/mesh_containment.cpp
  src/obstacle_distance_field.cpp
  src/ode_thread.cpp
  src/collision_world.cpp
  src/convex_penetration.cpp
  src/convex_hull.cpp
  src/hull_colliders.cpp
  src/ode_cache_warm_up.cpp)
target_include_directories(planner_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(planner_models
  PUBLIC planner_core Eigen3::Eigen PkgConfig::ODE
  PRIVATE ${urdfdom_LIBRARIES} planner_yaml assimp::assimp tinyxml2::tinyxml2 PkgConfig::CCD Qhull::qhull_r hand_warnings)
# The build tree's models/: only the last fallback of the run-time lookup
# (models_directory.hpp), so an installed handctl does not depend on it.
target_compile_definitions(planner_models PRIVATE HAND_MODELS_DIR="${HAND_DATA_DIR}")
