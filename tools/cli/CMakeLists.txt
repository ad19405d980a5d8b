# uavcov: the front door (sim, check, run, figure, paper, sweep, replay, report, certs, compose).
add_executable(uavcov
  certs_command.cpp
  check_command.cpp
  compose_command.cpp
  figure_command.cpp
  figures.cpp
  generated_blocks.cpp
  main.cpp
  paper.cpp
  paper_command.cpp
  replay_command.cpp
  report_command.cpp
  report_plots.cpp
  run_command.cpp
  run_summary.cpp
  scenario_options.cpp
  sim_command.cpp
  sweep_command.cpp
)
target_link_libraries(uavcov PRIVATE
  uavcov_nodes uavcov_input uavcov_sweep uavcov_plot uavcov_certs uavcov_launch uavcov_shell
  uavcov_compose uavcov_resources uavcov_record uavcov_warnings Boost::program_options
  nlohmann_json::nlohmann_json)
