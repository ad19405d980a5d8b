# uavcov: the front door (sim, check, and the launcher of the distributed runtime).
add_executable(uavcov
  main.cpp
  check_command.cpp
  scenario_options.cpp
  sim_command.cpp
)
target_link_libraries(uavcov PRIVATE uavcov_common uavcov_warnings Boost::program_options)
