# Every third-party dependency, found from the system (installed by
# toolchain/install-deps.sh, or from the cross sysroot). Nothing is vendored or
# downloaded at configure time.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Every binary's command line (cli/); header-only.
find_package(CLI11 2.1 REQUIRED)

pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)

# Debian ships Qhull's CMake package; the re-entrant C library is Qhull::qhull_r.
find_package(Qhull REQUIRED)

find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)

if(HAND_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(HAND_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
