# The container setup. docker/compose.yaml is what `uavcov compose scenarios/fig9.yaml` writes:
# it must stay so.
add_test(NAME containers_compose_file_current
  COMMAND bash -c "diff -u docker/compose.yaml <('$<TARGET_FILE:uavcov>' compose scenarios/fig9.yaml)"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(containers_compose_file_current PROPERTIES LABELS containers TIMEOUT 60)
