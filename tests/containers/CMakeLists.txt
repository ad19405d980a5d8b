# The container image and the compose swarm with podman (containers_test.sh; needs root). The
# image is built once from the package (fixture uavcov_image) on the package tests' Debian root;
# the cases share podman's state in <build>/containers, one at a time.
add_test(NAME containers_image
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/containers_test.sh image ${CMAKE_BINARY_DIR}
          ${PROJECT_VERSION} ${UAVCOV_DEBIAN_ROOT} ${PROJECT_SOURCE_DIR})
set_tests_properties(containers_image PROPERTIES
  FIXTURES_SETUP uavcov_image FIXTURES_REQUIRED "uavcov_deb;debian_root" LABELS containers
  TIMEOUT 1500 RESOURCE_LOCK podman SKIP_RETURN_CODE 77)

foreach(case driver fig9 fig9-loss team4)
  add_test(NAME containers_${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/containers_test.sh ${case} ${CMAKE_BINARY_DIR}
            ${PROJECT_VERSION} ${UAVCOV_DEBIAN_ROOT} ${PROJECT_SOURCE_DIR})
  # A swarm is 5 to 7 processes in real time: alone on a 2-core machine.
  set_tests_properties(containers_${case} PROPERTIES
    FIXTURES_REQUIRED uavcov_image LABELS containers TIMEOUT 600 RESOURCE_LOCK podman
    PROCESSORS 2 SKIP_RETURN_CODE 77)
endforeach()

# docker/compose.yaml is what `uavcov compose scenarios/fig9.yaml` writes: it must stay so.
add_test(NAME containers_compose_file_current
  COMMAND bash -c "diff -u docker/compose.yaml <('$<TARGET_FILE:uavcov>' compose scenarios/fig9.yaml)"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(containers_compose_file_current PROPERTIES LABELS containers TIMEOUT 60)
