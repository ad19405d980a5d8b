# Unit tests of the front door's pure parts. Every source listed, no globbing.
add_executable(uavcov_cli_tests
  checked_options_test.cpp
  generated_blocks_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../generated_blocks.cpp
  ${PROJECT_SOURCE_DIR}/tools/shell/checked_options.cpp
)
target_include_directories(uavcov_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/tools/shell)
target_compile_features(uavcov_cli_tests PRIVATE cxx_std_20)
target_link_libraries(uavcov_cli_tests PRIVATE Boost::program_options GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_cli_tests)

# What uavcov loads when it starts: not GDAL (see the script).
add_test(NAME uavcov_starts_without_gdal
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:uavcov> -P ${CMAKE_CURRENT_SOURCE_DIR}/no_gdal_at_start.cmake)
