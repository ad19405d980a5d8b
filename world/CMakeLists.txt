# uavcov-world: the simulation clock, the targets, every UAV's camera, the mission briefing.
add_executable(uavcov-world
  main.cpp
  world_node.cpp
)
target_link_libraries(uavcov-world PRIVATE uavcov_shell uavcov_nodes uavcov_input uavcov_warnings)
