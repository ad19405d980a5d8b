# Unit tests of uavcov_model. Every source listed, no globbing.
add_executable(uavcov_model_tests
  link_model_test.cpp
)
target_link_libraries(uavcov_model_tests PRIVATE uavcov_model GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_model_tests)
