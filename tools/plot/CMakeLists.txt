# The plotting script (matplotlib) and how the front door calls it. The script goes beside the
# binaries (bin/plot/), where plot_script.cpp looks for it.
add_library(uavcov_plot STATIC
  plot_script.cpp
)
target_include_directories(uavcov_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_plot PRIVATE uavcov_warnings)
set(UAVCOV_PLOT_SCRIPT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/plot/uavcov_plot.py)
add_custom_command(OUTPUT ${UAVCOV_PLOT_SCRIPT}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/uavcov_plot.py ${UAVCOV_PLOT_SCRIPT}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavcov_plot.py)
add_custom_target(uavcov_plot_script DEPENDS ${UAVCOV_PLOT_SCRIPT})
add_dependencies(uavcov_plot uavcov_plot_script)
