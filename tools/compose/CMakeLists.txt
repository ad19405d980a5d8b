# The compose file of a swarm (`uavcov compose`): one container per process of a scenario.
add_library(uavcov_compose STATIC
  compose_file.cpp
)
target_include_directories(uavcov_compose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(uavcov_compose PUBLIC cxx_std_20)
target_link_libraries(uavcov_compose PRIVATE uavcov_warnings)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(test)
endif()
