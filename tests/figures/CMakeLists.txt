# `uavcov figure`, `uavcov sweep`, the HTML report and report.json's schema end to end, in
# process (no DDS). The browser test runs Chromium under tools/isolated, so the page is checked
# without any network.
set(UAVCOV_FIGURE_TEST_ARGS $<TARGET_FILE:uavcov> ${PROJECT_SOURCE_DIR})
add_test(NAME figure_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figure_test.sh ${UAVCOV_FIGURE_TEST_ARGS})
add_test(NAME sweep_csv
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh ${UAVCOV_FIGURE_TEST_ARGS})
add_test(NAME sweep_shard_merge
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shard_test.sh ${UAVCOV_FIGURE_TEST_ARGS})
add_test(NAME report_html_chromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/html_test.sh ${UAVCOV_FIGURE_TEST_ARGS})
add_test(NAME report_schema
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_schema_test.sh ${UAVCOV_FIGURE_TEST_ARGS})
set_tests_properties(figure_end_to_end sweep_csv sweep_shard_merge report_html_chromium report_schema
  PROPERTIES TIMEOUT 300)
