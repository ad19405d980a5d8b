# Unit tests of uavcov_world. Every source listed, no globbing.
add_executable(uavcov_world_tests
  briefing_test.cpp
  grid_terrain_test.cpp
  paper_analysis_test.cpp
  target_motion_test.cpp
  target_path_test.cpp
  world_sim_test.cpp
)
target_link_libraries(uavcov_world_tests PRIVATE uavcov_world uavcov_testing GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_world_tests)
