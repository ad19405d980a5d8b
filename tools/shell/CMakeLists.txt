# The skeleton every node executable's main shares: the bus options of the command line, the
# stop signals, the log, and the loop that drives a node over the DDS bus.
add_library(uavcov_shell STATIC
  bus_options.cpp
  checked_options.cpp
  node_shell.cpp
  stop_signal.cpp
)
target_include_directories(uavcov_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_shell PUBLIC uavcov_dds Boost::program_options PRIVATE uavcov_warnings)
