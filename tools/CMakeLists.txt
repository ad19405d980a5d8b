# uavcov: the front door (sim, check, and the launcher of the distributed runtime).
add_executable(uavcov
  main.cpp
  certificates.cpp
  certs_command.cpp
  check_command.cpp
  child_output.cpp
  child_process.cpp
  console.cpp
  run_command.cpp
  run_summary.cpp
  scenario_options.cpp
  sim_command.cpp
  batch_runner.cpp
  figure_command.cpp
  plot_script.cpp
  report_command.cpp
  sweep.cpp
  sweep_command.cpp
)
target_link_libraries(uavcov PRIVATE
  uavcov_common uavcov_wire uavcov_warnings Boost::program_options nlohmann_json::nlohmann_json)

# Figures, sweeps and reports: the plotting script goes beside the binary (bin/plot/), and
# `uavcov figure` finds the shipped scenarios in the source tree unless told otherwise.
target_compile_definitions(uavcov PRIVATE UAVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
set(UAVCOV_PLOT_SCRIPT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/plot/uavcov_plot.py)
add_custom_command(OUTPUT ${UAVCOV_PLOT_SCRIPT}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/plot/uavcov_plot.py ${UAVCOV_PLOT_SCRIPT}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot/uavcov_plot.py)
add_custom_target(uavcov_plot_script DEPENDS ${UAVCOV_PLOT_SCRIPT})
add_dependencies(uavcov uavcov_plot_script)
