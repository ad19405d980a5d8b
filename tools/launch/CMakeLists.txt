# Child processes with their output streams, the console that shows them, and the launcher of
# `uavcov run`.
add_library(uavcov_launch STATIC
  child_output.cpp
  child_process.cpp
  console.cpp
  launcher.cpp
)
target_include_directories(uavcov_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_launch PUBLIC uavcov_model PRIVATE uavcov_warnings)
