# The scenario model, the mission briefing and the messages the parts exchange: plain data.
add_library(uavcov_model STATIC
  link_model.cpp
  mission.cpp
  scenario.cpp
)
target_include_directories(uavcov_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(uavcov_model PUBLIC cxx_std_20)
target_link_libraries(uavcov_model PUBLIC Eigen3::Eigen PRIVATE uavcov_warnings)
