# uavcov: the front door (sim, check, and the launcher of the distributed runtime).
add_executable(uavcov
  main.cpp
  check_command.cpp
  child_output.cpp
  child_process.cpp
  console.cpp
  run_command.cpp
  run_summary.cpp
  scenario_options.cpp
  sim_command.cpp
)
target_link_libraries(uavcov PRIVATE
  uavcov_common uavcov_wire uavcov_warnings Boost::program_options nlohmann_json::nlohmann_json)
