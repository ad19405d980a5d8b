# uavcov-uav: one UAV node (common/nodes) over the DDS bus, in its own process.
add_executable(uavcov-uav
  main.cpp
)
target_link_libraries(uavcov-uav PRIVATE uavcov_shell uavcov_warnings)
