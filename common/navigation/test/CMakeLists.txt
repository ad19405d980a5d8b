# Unit tests of uavcov_navigation. Every source listed, no globbing.
add_executable(uavcov_navigation_tests
  collision_avoidance_test.cpp
  coverage_path_test.cpp
  guidance_test.cpp
  kinematics_test.cpp
  pursuit_selection_test.cpp
  rollout_planner_test.cpp
  search_front_test.cpp
  search_pattern_test.cpp
  team_partition_test.cpp
  team_search_test.cpp
  uav_agent_test.cpp
  uncertainty_test.cpp
)
target_link_libraries(uavcov_navigation_tests PRIVATE uavcov_navigation uavcov_testing GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_navigation_tests)
