# Unit tests of the node executables' skeleton: the log's lines, the shell options' checks,
# --version. No participant is created.
add_executable(uavcov_shell_tests shell_test.cpp)
target_link_libraries(uavcov_shell_tests PRIVATE uavcov_shell GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_shell_tests)

# --version on every shipped executable: the program's name, uavcov's version, and exit 0 (the
# text is printed only when the program exited 0, since the expression alone ignores the code).
foreach(exe uavcov uavcov-world uavcov-uav uavcov-monitor)
  add_test(NAME version_${exe}
    COMMAND sh -c "out=$(\"$0\" --version) && printf '%s\\n' \"$out\"" $<TARGET_FILE:${exe}>)
  set_tests_properties(version_${exe} PROPERTIES
    PASS_REGULAR_EXPRESSION "^${exe} ${PROJECT_VERSION}( \\(git [^)]+\\))?, Fast DDS [0-9.]+\n$")
endforeach()
