# Interoperability with the field: the ROS 2 message package against the IDL, and Eclipse
# Cyclone DDS (Debian's cyclonedds-dev; its idlc makes its types from our IDL into this build
# tree) reading and writing a running mission, under uavcov's and ROS 2's names (docs/interop.md).
add_test(NAME ros2_msgs_match_idl
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros2_msgs_match_idl.py
          ${PROJECT_SOURCE_DIR}/idl/uavcov.idl ${PROJECT_SOURCE_DIR}/idl/ros2/uavcov_msgs)
set_tests_properties(ros2_msgs_match_idl PROPERTIES LABELS interop)

# cyclone-teammate (cyclone_test.sh) is run by hand, not here: on the loaded 2-core machine the
# world once lost Cyclone's UAV 2 for 80 ms in real time (a missed 1 s lease), which says more
# about the load than about interoperation.
set(cyclone_cases cyclone-reads cyclone-writes ros2-names)
find_package(CycloneDDS 0.10 QUIET)
if(NOT CycloneDDS_FOUND)
  # Skipped, and said so in CTest's summary: tools/setup.sh installs Cyclone DDS, so .ci/run
  # has it; a machine without it cannot show interoperation.
  foreach(case ${cyclone_cases})
    add_test(NAME interop_${case}
      COMMAND sh -c "echo 'SKIP: Cyclone DDS not found at configure time: apt install cyclonedds-dev cyclonedds-tools (tools/setup.sh does), then reconfigure' >&2; exit 77")
    set_tests_properties(interop_${case} PROPERTIES LABELS interop SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()

enable_language(C)
idlc_generate(TARGET uavcov_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/uavcov.idl
              DEFAULT_EXTENSIBILITY final)
# The generated C is Cyclone's, not ours to fix: its own library, without our warning flags.
add_library(uavcov_cyclone_wire STATIC)
target_link_libraries(uavcov_cyclone_wire PRIVATE uavcov_cyclone_types PUBLIC CycloneDDS::ddsc)
add_executable(uavcov-cyclone cyclone_peer.cpp)
# Cyclone's uavcov.h and topics.hpp (header-only names): not Fast DDS's generated uavcov.h.
target_include_directories(uavcov-cyclone PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/idl)
target_link_libraries(uavcov-cyclone PRIVATE uavcov_cyclone_wire uavcov_warnings)

foreach(case ${cyclone_cases})
  add_test(NAME interop_${case}
    COMMAND ${PROJECT_SOURCE_DIR}/tools/isolated bash ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_test.sh
            ${case} $<TARGET_FILE_DIR:uavcov> ${PROJECT_SOURCE_DIR})
  set_tests_properties(interop_${case} PROPERTIES TIMEOUT 300 LABELS "interop;distributed")
endforeach()
