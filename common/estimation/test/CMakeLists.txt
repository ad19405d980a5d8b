# Unit tests of uavcov_estimation. Every source listed, no globbing.
add_executable(uavcov_estimation_tests
  belief_test.cpp
  kalman_filter_test.cpp
  target_predictor_test.cpp
)
target_link_libraries(uavcov_estimation_tests PRIVATE uavcov_estimation uavcov_testing GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_estimation_tests)
