# MCAP recordings (https://mcap.dev): a small writer and an in-order reader of our own, since no
# MCAP library is packaged for Debian. Pure C++: no DDS, no uavcov types.
add_library(uavcov_mcap STATIC
  crc32.cpp
  mcap_reader.cpp
  mcap_writer.cpp
)
target_include_directories(uavcov_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(uavcov_mcap PUBLIC cxx_std_20)
target_link_libraries(uavcov_mcap PRIVATE uavcov_warnings)
