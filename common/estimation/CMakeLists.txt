# What a UAV believes about the targets: prediction along known paths, the Kalman filter for
# unknown ones, and the team's shared belief.
add_library(uavcov_estimation STATIC
  belief.cpp
  kalman_filter.cpp
  target_predictor.cpp
)
target_include_directories(uavcov_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_estimation PUBLIC uavcov_world PRIVATE uavcov_warnings)
