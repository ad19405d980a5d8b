# Conversions between wire types and domain types, and docs/architecture.md's QoS numbers
# against the code's: pure functions, no DDS participant.
add_executable(uavcov_wire_tests
  architecture_doc_test.cpp
  naming_test.cpp
  security_key_test.cpp
  terrain_wire_test.cpp
  wire_convert_test.cpp
)
target_link_libraries(uavcov_wire_tests PRIVATE uavcov_dds uavcov_input GTest::gtest_main uavcov_warnings)
# Every shipped scenario's briefing makes the round trip; docs/architecture.md is checked.
target_compile_definitions(uavcov_wire_tests PRIVATE
  UAVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios" UAVCOV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(uavcov_wire_tests)

# Malformed samples on every per-tick topic during a real mission (needs root: its own
# network namespace).
add_executable(uavcov-inject injector.cpp)
target_link_libraries(uavcov-inject PRIVATE uavcov_shell uavcov_input uavcov_warnings Boost::program_options)
add_test(NAME wire_injected_malformed_samples
  COMMAND ${PROJECT_SOURCE_DIR}/tools/isolated bash ${CMAKE_CURRENT_SOURCE_DIR}/inject_test.sh
          $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
set_tests_properties(wire_injected_malformed_samples PROPERTIES TIMEOUT 300 LABELS "distributed;bad_input")

# --dds-profile's per-topic profiles and the wire names, on real participants (needs root: its
# own network namespace). One process for the suite: Fast DDS's factory keeps what it loaded.
add_executable(uavcov_dds_tests dds_profiles_test.cpp presence_test.cpp)
target_link_libraries(uavcov_dds_tests PRIVATE uavcov_dds GTest::gtest_main uavcov_warnings)
add_test(NAME wire_dds_profiles
  COMMAND ${PROJECT_SOURCE_DIR}/tools/isolated $<TARGET_FILE:uavcov_dds_tests>)
set_tests_properties(wire_dds_profiles PROPERTIES TIMEOUT 120 LABELS "distributed;interop")
