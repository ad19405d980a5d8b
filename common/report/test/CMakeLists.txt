# Unit tests of uavcov_report. Every source listed, no globbing.
add_executable(uavcov_report_tests
  link_statistics_test.cpp
  loss_statistics_test.cpp
  mission_recorder_test.cpp
  report_format_test.cpp
  report_folder_test.cpp
  revisit_statistics_test.cpp
)
target_link_libraries(uavcov_report_tests PRIVATE uavcov_report uavcov_testing GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_report_tests)
