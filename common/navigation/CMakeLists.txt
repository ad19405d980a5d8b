# The paper's algorithms and ours: kinematics (1)-(4), the sliding-mode law (11)-(12),
# uncertainty (13)-(16), pursuit selection (Algorithms 1-3), collision avoidance, the coverage
# baseline, the lost-target search and the team joining it, the rollout planner, and one UAV's
# whole decision loop.
add_library(uavcov_navigation STATIC
  algorithm_registry.cpp
  collision_avoidance.cpp
  coverage_path.cpp
  guidance.cpp
  kinematics.cpp
  pursuit_selection.cpp
  rollout_planner.cpp
  search_front.cpp
  search_pattern.cpp
  team_partition.cpp
  team_search.cpp
  uav_agent.cpp
  uncertainty.cpp
)
target_include_directories(uavcov_navigation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_navigation PUBLIC uavcov_estimation PRIVATE uavcov_warnings)
