cmake_minimum_required(VERSION 3.22)
project(poleguard VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A compiler cache where there is one (install_deps.sh installs ccache): the plain, sanitized and
# fuzzing builds of an unchanged tree, even from a fresh checkout, come back from it.
# -DPOLEGUARD_CCACHE=OFF compiles everything every time.
option(POLEGUARD_CCACHE "Compile through ccache when it is installed" ON)
find_program(POLEGUARD_CCACHE_PROGRAM ccache)
# Paths under the checkout are hashed relative to it, so a checkout elsewhere hits the same entries.
if(POLEGUARD_CCACHE AND POLEGUARD_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true ${POLEGUARD_CCACHE_PROGRAM})
endif()

# Portable by default; -DPOLEGUARD_NATIVE=ON tunes for the build machine only.
option(POLEGUARD_NATIVE "Compile with -march=native (binaries will not run on older CPUs)" OFF)
option(POLEGUARD_BUILD_TESTS "Build the tests" ON)
option(POLEGUARD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(POLEGUARD_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
option(POLEGUARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/run_sanitized_tests.sh)" OFF)
if(POLEGUARD_NATIVE)
  add_compile_options(-march=native)
endif()
if(POLEGUARD_SANITIZE)
  # Every UB report is fatal. vptr is left out: LCM 1.3.1's lcm-cpp-impl.hpp calls handlers through
  # casts of its subscription objects that the vptr check reports in every process, inside LCM's code.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(POLEGUARD_BUILD_FUZZERS)
  # Coverage and sanitizers on every library a harness reaches, not on the harness alone (the P2OS
  # harness saw 55 edges that way, 381 this way); any report is fatal, so a fuzzer fails on it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PoleguardLcmTypes)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm>=1.3.1)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium>=1.0.18)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc imgcodecs highgui)
find_package(zstd REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(detector)
add_subdirectory(simulator)
add_subdirectory(base_driver)
add_subdirectory(controller)
add_subdirectory(sensor_driver)
add_subdirectory(logplayer)
add_subdirectory(viewer)
add_subdirectory(launch)
add_subdirectory(teleop)
add_subdirectory(tools)
include(PoleguardInstall)

if(POLEGUARD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(POLEGUARD_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(POLEGUARD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
