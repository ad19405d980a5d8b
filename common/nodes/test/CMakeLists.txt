# Unit tests of uavcov_nodes. Every source listed, no globbing.
add_executable(uavcov_nodes_tests
  comm_mission_test.cpp
  memory_bus_test.cpp
  mission_runner_test.cpp
  protocol_test.cpp
  rollout_mission_test.cpp
  team_inbox_test.cpp
  terrain_mission_test.cpp
  unknown_paths_test.cpp
)
target_link_libraries(uavcov_nodes_tests PRIVATE uavcov_nodes uavcov_input uavcov_testing GTest::gtest_main uavcov_warnings)
# The mission-level tests run shipped scenarios.
target_compile_definitions(uavcov_nodes_tests PRIVATE UAVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(uavcov_nodes_tests)
