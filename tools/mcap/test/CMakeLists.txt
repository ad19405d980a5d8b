# Unit tests of uavcov_mcap. Every source listed, no globbing.
add_executable(uavcov_mcap_tests
  mcap_test.cpp
)
target_link_libraries(uavcov_mcap_tests PRIVATE uavcov_mcap GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_mcap_tests)
