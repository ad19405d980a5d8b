# `uavcov run` against fake children (shell scripts in fakes/): no DDS, no network namespace.
add_test(NAME launcher_fakes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launcher_test.sh $<TARGET_FILE:uavcov> ${PROJECT_SOURCE_DIR})
set_tests_properties(launcher_fakes PROPERTIES TIMEOUT 300)
