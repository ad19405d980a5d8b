# The Debian package end to end (needs root and Debian's mirror): `package_deb` builds it with
# CPack, `debian_root` makes a clean Debian 12 root tarball with mmdebstrap (kept in the build
# folder between runs, also for the container tests), `package_install_fig9` installs the
# package there and flies figure 9 from the installed files only (package_test.sh).
add_test(NAME package_deb
  COMMAND ${CMAKE_CPACK_COMMAND} -G DEB --config ${CMAKE_BINARY_DIR}/CPackConfig.cmake
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(package_deb PROPERTIES FIXTURES_SETUP uavcov_deb LABELS package TIMEOUT 600)

add_test(NAME debian_root COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/debian_root.sh ${UAVCOV_DEBIAN_ROOT})
set_tests_properties(debian_root PROPERTIES
  FIXTURES_SETUP debian_root LABELS "package;containers" TIMEOUT 900 SKIP_RETURN_CODE 77)

add_test(NAME package_install_fig9
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION}
          ${UAVCOV_DEBIAN_ROOT} ${PROJECT_SOURCE_DIR})
set_tests_properties(package_install_fig9 PROPERTIES
  FIXTURES_REQUIRED "uavcov_deb;debian_root" LABELS package TIMEOUT 1500 SKIP_RETURN_CODE 77
  PROCESSORS 2)
