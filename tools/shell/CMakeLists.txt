# The skeleton every node executable's main shares: the bus options of the command line and the
# stop signals.
add_library(uavcov_shell STATIC
  bus_options.cpp
  stop_signal.cpp
)
target_include_directories(uavcov_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_shell PUBLIC uavcov_dds Boost::program_options PRIVATE uavcov_warnings)
