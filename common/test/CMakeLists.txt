# Unit tests of the pure core (common/). One executable; every source listed, no globbing.
add_executable(uavcov_common_tests
  belief_test.cpp
  collision_avoidance_test.cpp
  coverage_path_test.cpp
  elevation_raster_test.cpp
  grid_terrain_test.cpp
  guidance_test.cpp
  kalman_filter_test.cpp
  kinematics_test.cpp
  loss_statistics_test.cpp
  mission_runner_test.cpp
  paper_analysis_test.cpp
  pursuit_selection_test.cpp
  revisit_statistics_test.cpp
  rollout_planner_test.cpp
  scenario_loader_test.cpp
  search_pattern_test.cpp
  target_motion_test.cpp
  target_path_test.cpp
  target_predictor_test.cpp
  terrain_mission_test.cpp
  uav_agent_test.cpp
  uncertainty_test.cpp
  unknown_paths_test.cpp
  world_sim_test.cpp
)
# The mission-level tests of issue 9 run shipped scenarios.
target_compile_definitions(uavcov_common_tests PRIVATE
  UAVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(uavcov_common_tests PRIVATE uavcov_common GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_common_tests)
