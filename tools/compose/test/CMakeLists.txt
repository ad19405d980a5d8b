# Unit tests of uavcov_compose. Every source listed, no globbing.
add_executable(uavcov_compose_tests
  compose_file_test.cpp
)
target_link_libraries(uavcov_compose_tests PRIVATE uavcov_compose GTest::gtest_main uavcov_warnings yaml-cpp)
gtest_discover_tests(uavcov_compose_tests)
