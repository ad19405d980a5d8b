# Record and replay (record_test.sh): real uavcov processes over Fast DDS, the monitor recording.
#   record_lockstep  a figure 9 lockstep run recorded and replayed to the same report; in
#                    tools/isolated. It leaves its recording and report in record/lockstep for:
#   record_readers   the field's own readers from npm (@mcap/core, @foxglove/omgidl-*) on that
#                    recording. record_npm_setup (npm_setup.sh) installs them into the build tree
#                    at test time (never into git); when npm or its registry is out of reach it
#                    says so, and the cases that need them are skipped (exit 77).
#   record_lossy     a real-time run over a lossy network of namespaces it makes itself.
#   record_foxglove  the monitor's live view, received by @foxglove/ws-protocol's client (npm, as
#                    record_readers; skipped the same way), in tools/isolated.
# All need root, as CI has.
set(UAVCOV_RECORD_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME record_npm_setup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_test.sh npm
  $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR} ${UAVCOV_RECORD_WORK})
set_tests_properties(record_npm_setup PROPERTIES FIXTURES_SETUP record_npm TIMEOUT 400 LABELS record)
foreach(case lockstep lossy readers foxglove)
  set(command bash ${CMAKE_CURRENT_SOURCE_DIR}/record_test.sh ${case} $<TARGET_FILE_DIR:uavcov>
      ${PROJECT_SOURCE_DIR} ${UAVCOV_RECORD_WORK})
  if(case STREQUAL lockstep OR case STREQUAL foxglove)
    list(PREPEND command ${PROJECT_SOURCE_DIR}/tools/isolated)
  endif()
  add_test(NAME record_${case} COMMAND ${command})
  set_tests_properties(record_${case} PROPERTIES TIMEOUT 400 LABELS record PROCESSORS 2)
endforeach()
set_tests_properties(record_lockstep PROPERTIES FIXTURES_SETUP record_lockstep_file)
set_tests_properties(record_readers PROPERTIES FIXTURES_REQUIRED "record_lockstep_file;record_npm"
  SKIP_RETURN_CODE 77)
set_tests_properties(record_foxglove PROPERTIES FIXTURES_REQUIRED record_npm SKIP_RETURN_CODE 77)
