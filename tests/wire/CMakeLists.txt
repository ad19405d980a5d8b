# Conversions between wire types and domain types: pure functions, no DDS participant.
add_executable(uavcov_wire_tests
  terrain_wire_test.cpp
  wire_convert_test.cpp
)
target_link_libraries(uavcov_wire_tests PRIVATE uavcov_wire GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_wire_tests)
