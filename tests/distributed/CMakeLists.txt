# The distributed runtime end to end: real processes over Fast DDS, each case in its own network
# namespace (tools/isolated; needs root, as CI has).
foreach(case determinism determinism-comm unknown-paths manual-order late-joiner realtime duplicate-id sigint discovery-server monitor-dies)
  add_test(NAME distributed_${case}
    COMMAND ${PROJECT_SOURCE_DIR}/tools/isolated bash ${CMAKE_CURRENT_SOURCE_DIR}/distributed_test.sh
            ${case} $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
  set_tests_properties(distributed_${case} PROPERTIES TIMEOUT 300 LABELS distributed)
endforeach()
