# What a run reports: revisit and loss statistics, the recorder that computes them from ground
# truth, and the report folder: its number format, its writer (files and page) and its reader.
add_library(uavcov_report STATIC
  checkpoint.cpp
  link_statistics.cpp
  loss_statistics.cpp
  mission_report.cpp
  report_files.cpp
  report_format.cpp
  report_html.cpp
  report_reader.cpp
  revisit_statistics.cpp
)
target_include_directories(uavcov_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_report
  PUBLIC uavcov_world
  PRIVATE uavcov_warnings nlohmann_json::nlohmann_json)
