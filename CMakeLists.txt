cmake_minimum_required(VERSION 3.25)
project(uavcov VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

# Every executable lands in <build>/bin so that the launcher finds its siblings, and the shipped
# files in <build>/share/uavcov, as they are installed (tools/resources, tools/package).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
file(RELATIVE_PATH UAVCOV_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/uavcov)
cmake_path(SET UAVCOV_BUILD_DATA_DIR NORMALIZE ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${UAVCOV_DATA_FROM_BIN})

# uavcov_ship(SOURCE DESTINATION): the file or folder SOURCE is shipped as
# share/uavcov/DESTINATION: installed there, and linked into the build tree's share/uavcov/ so
# that an executable finds it the same way built and installed.
function(uavcov_ship source destination)
  set(link ${UAVCOV_BUILD_DATA_DIR}/${destination})
  cmake_path(GET link PARENT_PATH link_folder)
  file(MAKE_DIRECTORY ${link_folder})
  file(CREATE_LINK ${source} ${link} SYMBOLIC)
  cmake_path(GET destination PARENT_PATH folder)
  if(IS_DIRECTORY ${source})
    install(DIRECTORY ${source}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uavcov/${destination})
  else()
    cmake_path(GET destination FILENAME name)
    install(FILES ${source} DESTINATION ${CMAKE_INSTALL_DATADIR}/uavcov/${folder} RENAME ${name})
  endif()
endfunction()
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
  # The clean Debian 12 root of the package and container tests (tests/package/debian_root.sh).
  set(UAVCOV_DEBIAN_ROOT ${CMAKE_BINARY_DIR}/debian/bookworm-minbase.tar)
  add_subdirectory(tests/launcher)
  add_subdirectory(tests/figures)
  add_subdirectory(tests/wire)
  add_subdirectory(tests/distributed)
  add_subdirectory(tests/discovery)
  add_subdirectory(tests/results)
  add_subdirectory(tests/security)
  add_subdirectory(tests/net)
  add_subdirectory(tests/scenarios_bad)
  add_subdirectory(tests/package)
  add_subdirectory(tests/containers)
  add_subdirectory(tests/record)
  add_subdirectory(tests/interop)
endif()
if(UAVCOV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
