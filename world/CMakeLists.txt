# uavcov-world: the world node (common/nodes) over the DDS bus, in its own process.
add_executable(uavcov-world
  main.cpp
)
target_link_libraries(uavcov-world PRIVATE uavcov_shell uavcov_input uavcov_warnings)
