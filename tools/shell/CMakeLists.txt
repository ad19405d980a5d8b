# The skeleton every node executable's main shares: the bus options of the command line, the
# stop signals, the log, the loop that drives a node over the DDS bus, and --version.
add_library(uavcov_shell STATIC
  bus_options.cpp
  checked_options.cpp
  node_shell.cpp
  stop_signal.cpp
  version.cpp
)
target_include_directories(uavcov_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_shell PUBLIC uavcov_dds Boost::program_options PRIVATE uavcov_warnings)

# The version header is written at build time, not at configure time, so that it follows the
# commits (version.cmake rewrites it only when it changes).
set(UAVCOV_VERSION_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(uavcov_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${UAVCOV_VERSION_DIR}/uavcov_version.hpp -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${UAVCOV_VERSION_DIR}/uavcov_version.hpp
  COMMENT "uavcov_version.hpp"
  VERBATIM)
add_dependencies(uavcov_shell uavcov_version_header)
target_include_directories(uavcov_shell PRIVATE ${UAVCOV_VERSION_DIR})
