# uavcov-monitor: the monitor node (common/nodes) over the DDS bus, in its own process.
add_executable(uavcov-monitor
  main.cpp
)
target_link_libraries(uavcov-monitor PRIVATE uavcov_shell uavcov_record uavcov_foxglove uavcov_warnings)
