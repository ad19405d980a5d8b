cmake_minimum_required(VERSION 3.25)
project(uavcov VERSION 0.1.0 LANGUAGES CXX)

# Every executable lands in <build>/bin so that the launcher finds its siblings.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(UAVCOV_WERROR "Treat warnings as errors" OFF)
option(UAVCOV_BUILD_TESTS "Build the tests" ON)
option(UAVCOV_BUILD_BENCHMARKS "Build the Google Benchmarks" ON)
option(UAVCOV_BUILD_FUZZERS "Run the libFuzzer scenario-loader test (needs clang)" ON)

# Warnings are set per target through this interface library, never globally.
add_library(uavcov_warnings INTERFACE)
target_compile_options(uavcov_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wimplicit-fallthrough $<$<BOOL:${UAVCOV_WERROR}>:-Werror>)
# Bit-identical results across processes need the same strict IEEE arithmetic everywhere.
target_compile_options(uavcov_warnings INTERFACE -fno-fast-math -ffp-contract=off)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

if(UAVCOV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(UAVCOV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(world)
add_subdirectory(agents)
add_subdirectory(tools)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(tests/launcher)
  add_subdirectory(tests/figures)
  add_subdirectory(tests/wire)
  add_subdirectory(tests/distributed)
  add_subdirectory(tests/discovery)
  add_subdirectory(tests/results)
  add_subdirectory(tests/security)
  add_subdirectory(tests/net)
  add_subdirectory(tests/scenarios_bad)
  add_subdirectory(tests/interop)
endif()
if(UAVCOV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
