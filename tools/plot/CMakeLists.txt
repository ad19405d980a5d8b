# The plotting script (matplotlib) and how the front door calls it. The script is shipped as
# share/uavcov/plot/uavcov_plot.py (tools/package), where plot_script.cpp finds it.
add_library(uavcov_plot STATIC
  plot_script.cpp
)
target_include_directories(uavcov_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_plot PRIVATE uavcov_resources uavcov_warnings)
