# A mission across network namespaces with multicast blocked: discovery through the server.
add_test(NAME discovery_server_namespaces
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/discovery_server_test.sh $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
set_tests_properties(discovery_server_namespaces PROPERTIES TIMEOUT 300 LABELS "distributed;net")
