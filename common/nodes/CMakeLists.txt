# The world, UAV and monitor nodes, and the in-process runner that composes them.
add_library(uavcov_nodes STATIC
  mission_runner.cpp
)
target_include_directories(uavcov_nodes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_nodes PUBLIC uavcov_navigation uavcov_report PRIVATE uavcov_warnings)
