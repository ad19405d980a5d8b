# Malformed scenario files against `uavcov check`, and the scenario-loader fuzzer (clang only).
add_test(NAME bad_scenarios
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenarios.sh $<TARGET_FILE:uavcov>)
set_tests_properties(bad_scenarios PROPERTIES TIMEOUT 120 LABELS bad_input)

find_program(UAVCOV_CLANGXX NAMES clang++ clang++-14)
if(UAVCOV_BUILD_FUZZERS AND UAVCOV_CLANGXX)
  # Compiled by the test itself (a clang build beside the gcc one); 60 s of fuzzing.
  add_test(NAME fuzz_scenario_loader
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_test.sh ${PROJECT_SOURCE_DIR} 60 ${UAVCOV_CLANGXX})
  set_tests_properties(fuzz_scenario_loader PROPERTIES TIMEOUT 300 LABELS "bad_input;fuzz")
endif()
