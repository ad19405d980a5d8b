# The world: how targets move, the ground, what a camera sees, the briefing, and the paper's
# conditions on a scenario's geometry.
add_library(uavcov_world STATIC
  briefing.cpp
  camera.cpp
  grid_terrain.cpp
  paper_analysis.cpp
  procedural_terrain.cpp
  target_motion.cpp
  target_path.cpp
  world_sim.cpp
)
target_include_directories(uavcov_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_world PUBLIC uavcov_model PRIVATE uavcov_warnings)
