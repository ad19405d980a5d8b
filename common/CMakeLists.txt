# The pure core: algorithms, scenario model, statistics and the in-process runner. No DDS here.
add_library(uavcov_common STATIC
  belief.cpp
  camera.cpp
  collision_avoidance.cpp
  coverage_path.cpp
  guidance.cpp
  kinematics.cpp
  messages.cpp
  mission.cpp
  mission_report.cpp
  mission_runner.cpp
  paper_analysis.cpp
  pursuit_selection.cpp
  report_files.cpp
  revisit_statistics.cpp
  scenario.cpp
  scenario_loader.cpp
  target_motion.cpp
  target_path.cpp
  target_predictor.cpp
  terrain_factory.cpp
  uav_agent.cpp
  uncertainty.cpp
  world_sim.cpp
)
target_include_directories(uavcov_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(uavcov_common PUBLIC cxx_std_20)
target_link_libraries(uavcov_common
  PUBLIC Eigen3::Eigen
  PRIVATE uavcov_warnings yaml-cpp nlohmann_json::nlohmann_json)
