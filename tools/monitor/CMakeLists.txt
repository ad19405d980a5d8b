# uavcov-monitor: listens to the bus, computes the revisit statistics, writes the report.
add_executable(uavcov-monitor
  main.cpp
  monitor_node.cpp
)
target_link_libraries(uavcov-monitor PRIVATE uavcov_shell uavcov_nodes uavcov_input uavcov_warnings)
