# Unit tests of uavcov_input. Every source listed, no globbing.
add_executable(uavcov_input_tests
  elevation_raster_test.cpp
  scenario_loader_test.cpp
)
target_link_libraries(uavcov_input_tests PRIVATE uavcov_input uavcov_testing GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_input_tests)
