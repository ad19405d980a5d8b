# DDS Security for a team: a CA, one identity per process, governance and permissions.
add_library(uavcov_certs STATIC
  certificates.cpp
)
target_include_directories(uavcov_certs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_certs PUBLIC uavcov_dds PRIVATE uavcov_warnings)
