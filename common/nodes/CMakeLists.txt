# The world, UAV and monitor nodes over the bus seam, the in-memory bus, and the in-process
# runner that composes them.
add_library(uavcov_nodes STATIC
  memory_bus.cpp
  mission_runner.cpp
  monitor_node.cpp
  team_inbox.cpp
  trust.cpp
  uav_node.cpp
  world_node.cpp
)
target_include_directories(uavcov_nodes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_nodes PUBLIC uavcov_navigation uavcov_report PRIVATE uavcov_warnings)
