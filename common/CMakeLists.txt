# The pure core: algorithms, scenario model, statistics and the in-process runner. No DDS here.

# The embedded default mission, generated into the build tree from the shipped scenario.
set(UAVCOV_DEFAULT_MISSION_FILE ${PROJECT_SOURCE_DIR}/scenarios/fig9.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${UAVCOV_DEFAULT_MISSION_FILE})
file(READ ${UAVCOV_DEFAULT_MISSION_FILE} UAVCOV_DEFAULT_MISSION)
configure_file(default_mission.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_mission.cpp @ONLY)

add_library(uavcov_common STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/default_mission.cpp
  belief.cpp
  camera.cpp
  collision_avoidance.cpp
  coverage_path.cpp
  elevation_raster.cpp
  geotiff_io.cpp
  grid_terrain.cpp
  guidance.cpp
  kalman_filter.cpp
  kinematics.cpp
  loss_statistics.cpp
  messages.cpp
  mission.cpp
  mission_report.cpp
  mission_runner.cpp
  paper_analysis.cpp
  procedural_terrain.cpp
  pursuit_selection.cpp
  report_files.cpp
  report_html.cpp
  revisit_statistics.cpp
  rollout_planner.cpp
  scenario.cpp
  scenario_loader.cpp
  search_pattern.cpp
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
# GeoTIFF elevation files are read through GDAL, in geotiff_io.cpp only.
find_package(GDAL REQUIRED)
target_link_libraries(uavcov_common PRIVATE GDAL::GDAL)
