# Recordings of the bus (MCAP, tools/mcap) made in the monitor process, and their replay through
# the monitor node offline (`uavcov replay`). recording_format.hpp says what a recording holds.

# The IDL goes into every recording as its channels' schema: embedded at build time from the
# wire contract itself.
set(UAVCOV_IDL_FILE ${PROJECT_SOURCE_DIR}/idl/uavcov.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${UAVCOV_IDL_FILE})
file(READ ${UAVCOV_IDL_FILE} UAVCOV_IDL_TEXT)
configure_file(uavcov_idl.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/uavcov_idl.cpp @ONLY)

add_library(uavcov_record STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/uavcov_idl.cpp
  recorder.cpp
  replay.cpp
)
target_include_directories(uavcov_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_record
  PUBLIC uavcov_mcap uavcov_dds uavcov_nodes
  PRIVATE uavcov_warnings nlohmann_json::nlohmann_json)
