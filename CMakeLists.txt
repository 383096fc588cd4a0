cmake_minimum_required(VERSION 3.25)

project(CableDyn
  VERSION 0.1.0
  DESCRIPTION "Implicit solver for mooring lines and dynamic power cables"
  LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CABLEDYN_BUILD_TESTS "Build the test suite" ON)
option(CABLEDYN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CABLEDYN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CableDynWarnings)
include(CableDynDependencies)

add_subdirectory(cabledyn_core)
add_subdirectory(cabledyn_capi)
add_subdirectory(openfast_glue)
add_subdirectory(cabledyn_driver)

if(CABLEDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(CableDynInstall)
