cmake_minimum_required(VERSION 3.24)
project(terraclean VERSION 0.1.0 LANGUAGES CXX)

# Build options. Tests and benchmarks are built only for the top-level project
# and never into a wheel unless asked (scripts/test.sh asks).
if(DEFINED SKBUILD)
  set(_terraclean_default_tests OFF)
else()
  set(_terraclean_default_tests ${PROJECT_IS_TOP_LEVEL})
endif()
option(TERRACLEAN_BUILD_TESTS "Build the GoogleTest suite and register it with CTest" ${_terraclean_default_tests})
option(TERRACLEAN_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)
option(TERRACLEAN_BUILD_PYTHON "Build the pybind11 module terraclean._core" ${SKBUILD})
option(TERRACLEAN_BUILD_FUZZERS "Build the fuzz harnesses in fuzz/" OFF)
set(TERRACLEAN_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
option(TERRACLEAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TerracleanDependencies)
include(TerracleanWarnings)

add_subdirectory(cpp/geometry)
add_subdirectory(cpp/scenario)
add_subdirectory(cpp/planning)
add_subdirectory(cpp/sim)
add_subdirectory(cpp/control)
add_subdirectory(cpp/behavior)
add_subdirectory(cpp/render)
add_subdirectory(cpp/apps)

if(TERRACLEAN_BUILD_PYTHON)
  add_subdirectory(cpp/bindings)
endif()

if(TERRACLEAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(TERRACLEAN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(TERRACLEAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
