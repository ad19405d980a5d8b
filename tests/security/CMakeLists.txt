# DDS Security end to end: certificates, a secured run against the reference, intruders, refused
# writers and a loopback capture. Each case runs in its own network namespace (tools/isolated;
# needs root, as CI has).
add_executable(uavcov-intruder intruder.cpp)
target_link_libraries(uavcov-intruder PRIVATE uavcov_shell uavcov_input uavcov_warnings Boost::program_options)

foreach(case certs same-report intruders refused-writer capture liar liar-first)
  add_test(NAME security_${case}
    COMMAND ${PROJECT_SOURCE_DIR}/tools/isolated bash ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh
            ${case} $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
  set_tests_properties(security_${case} PROPERTIES TIMEOUT 300 LABELS security)
endforeach()
