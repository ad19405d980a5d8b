# uavcov-uav: one UAV of the team, its own process.
add_executable(uavcov-uav
  main.cpp
  uav_node.cpp
)
target_link_libraries(uavcov-uav PRIVATE uavcov_shell uavcov_nodes uavcov_input uavcov_warnings)
