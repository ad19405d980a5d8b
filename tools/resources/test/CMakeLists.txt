# Unit tests of uavcov_resources. Every source listed, no globbing.
add_executable(uavcov_resources_tests
  resources_test.cpp
)
target_link_libraries(uavcov_resources_tests PRIVATE uavcov_resources GTest::gtest_main uavcov_warnings)
# The layout the library was configured with, to build fake prefixes the same way.
target_compile_definitions(uavcov_resources_tests PRIVATE UAVCOV_DATA_FROM_BIN="${UAVCOV_DATA_FROM_BIN}")
gtest_discover_tests(uavcov_resources_tests)
