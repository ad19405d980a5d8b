# The wire contract: types generated from uavcov.idl at build time (into the build tree, never
# committed), topic names, and the validated conversions to and from the domain types of common/.
# The DDS runtime that carries them is in dds/.
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(UAVCOV_IDL ${CMAKE_CURRENT_SOURCE_DIR}/uavcov.idl)
set(UAVCOV_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(UAVCOV_GENERATED
  ${UAVCOV_GENERATED_DIR}/uavcov.cxx
  ${UAVCOV_GENERATED_DIR}/uavcov.h
  ${UAVCOV_GENERATED_DIR}/uavcovPubSubTypes.cxx
  ${UAVCOV_GENERATED_DIR}/uavcovPubSubTypes.h)
add_custom_command(
  OUTPUT ${UAVCOV_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${UAVCOV_GENERATED_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${UAVCOV_GENERATED_DIR} ${UAVCOV_IDL}
  DEPENDS ${UAVCOV_IDL}
  COMMENT "fastddsgen uavcov.idl"
  VERBATIM)

add_library(uavcov_wire STATIC
  ${UAVCOV_GENERATED_DIR}/uavcov.cxx
  ${UAVCOV_GENERATED_DIR}/uavcovPubSubTypes.cxx
  terrain_wire.cpp
  wire_convert.cpp
)
# Generated code is not ours to fix: it gets no warnings flags; our sources get all of them.
set_source_files_properties(
  ${UAVCOV_GENERATED_DIR}/uavcov.cxx ${UAVCOV_GENERATED_DIR}/uavcovPubSubTypes.cxx
  PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(uavcov_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(uavcov_wire SYSTEM PUBLIC ${UAVCOV_GENERATED_DIR})
target_link_libraries(uavcov_wire
  PUBLIC uavcov_world fastrtps fastcdr
  PRIVATE uavcov_warnings)
add_subdirectory(dds)
