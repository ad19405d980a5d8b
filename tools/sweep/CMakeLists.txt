# Many in-process missions at once on worker threads, and the grid of a sweep.
add_library(uavcov_sweep STATIC
  batch_runner.cpp
  sweep.cpp
)
target_include_directories(uavcov_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_sweep
  PUBLIC uavcov_nodes uavcov_input
  PRIVATE uavcov_warnings nlohmann_json::nlohmann_json)
