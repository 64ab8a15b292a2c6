cmake_minimum_required(VERSION 3.25)
project(seakeep VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the numerics are meant to be run, and benchmarked, optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEAKEEP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SEAKEEP_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(SEAKEEP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEAKEEP_FUZZ "Build libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SeakeepCompileOptions)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(strip)
add_subdirectory(acv_kernel)
add_subdirectory(waves)
add_subdirectory(hullgen)
add_subdirectory(cli)

if(SEAKEEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SEAKEEP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SEAKEEP_FUZZ)
  add_subdirectory(fuzz)
endif()
