cmake_minimum_required(VERSION 3.25)
project(thermolio VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "3D thermographic inspection: LiDAR-inertial odometry fused with calibrated LWIR")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# The default build (RelWithDebInfo) carries line tables only (-g1): crash backtraces and profiles name
# file:line, and it compiles a third faster than with full debug information (-g); the code is the same.
# Configure -DCMAKE_BUILD_TYPE=Debug for a debugger session with variables. Flags a user set are kept.
foreach(lang C CXX)
  if(CMAKE_${lang}_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG")
    set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "RelWithDebInfo flags" FORCE)
  endif()
endforeach()

option(THERMOLIO_BUILD_TESTS "Build unit and integration tests" ON)
option(THERMOLIO_BUILD_BENCH "Build benchmarks under tests/bench" ON)
option(THERMOLIO_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(THERMOLIO_SANITIZE "" CACHE STRING "Sanitizers for our targets, e.g. address,undefined")
# Unity builds: each target compiles its sources a few at a time in one translation unit (unit-test
# programs: all at once, tests/unit/CMakeLists.txt), so the heavy headers (Eigen, PCL, OpenCV, GoogleTest)
# are parsed once a batch instead of once a file. Every file keeps its internal names distinct within its
# target for this. OFF builds file by file, e.g. to see which file a compile error is in.
option(THERMOLIO_UNITY_BUILD "Build targets as unity (batched) translation units" ON)
set(CMAKE_UNITY_BUILD ${THERMOLIO_UNITY_BUILD})

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ThermolioTargets)

find_package(CycloneDDS 0.10 REQUIRED)
find_package(draco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

set(THERMOLIO_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(THERMOLIO_RUNTIME_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${THERMOLIO_RUNTIME_DIR})

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(daemon)
add_subdirectory(clients)
add_subdirectory(sim)

if(THERMOLIO_BUILD_TESTS OR THERMOLIO_BUILD_BENCH OR THERMOLIO_BUILD_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

if(THERMOLIO_UNITY_BUILD)
  thermolio_relocatable_unity()
endif()
