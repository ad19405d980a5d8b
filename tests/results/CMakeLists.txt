# The paper's section 5 ordering of the algorithms, over seeds 1-10, in-process.
add_test(NAME results_paper_ordering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ordering_test.sh $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
set_tests_properties(results_paper_ordering PROPERTIES TIMEOUT 300)
