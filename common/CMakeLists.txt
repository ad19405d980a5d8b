# The pure core, no DDS anywhere below this folder. One library per layer, each over the ones
# before it; every layer's unit tests are in its test/ folder.
#   model       the scenario, the mission and the messages: plain data
#   world       target motion, terrain, camera, the world's simulation and the briefing
#   estimation  what a UAV believes about the targets: prediction, Kalman filter, belief
#   navigation  the paper's algorithms (and ours): kinematics, guidance, selection, avoidance
#   report      revisit and loss statistics, the recorder, the report files
#   input       scenario files, elevation files, the terrain a scenario asks for
#   nodes       world, UAV and monitor over the bus seam, and the in-process runner
add_subdirectory(model)
add_subdirectory(world)
add_subdirectory(estimation)
add_subdirectory(navigation)
add_subdirectory(report)
add_subdirectory(input)
add_subdirectory(nodes)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(testing)
  add_subdirectory(model/test)
  add_subdirectory(world/test)
  add_subdirectory(estimation/test)
  add_subdirectory(navigation/test)
  add_subdirectory(report/test)
  add_subdirectory(input/test)
  add_subdirectory(nodes/test)
endif()
