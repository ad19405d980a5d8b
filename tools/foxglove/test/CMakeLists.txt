# Unit tests of uavcov_foxglove. Every source listed, no globbing.
add_executable(uavcov_foxglove_tests
  foxglove_server_test.cpp
  live_view_test.cpp
)
target_link_libraries(uavcov_foxglove_tests PRIVATE
  uavcov_foxglove uavcov_testing GTest::gtest_main uavcov_warnings Boost::boost
  nlohmann_json::nlohmann_json)
gtest_discover_tests(uavcov_foxglove_tests)
