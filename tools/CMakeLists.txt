# The front door and what it is built from, one folder a job:
#   cli      `uavcov`: sim, run, check, figure, paper, sweep, report, certs
#   launch   the launcher of `uavcov run`: child processes, their output, the console
#   sweep    many in-process missions at once, and the sweep grid
#   plot     the plotting script and how it is called
#   certs    DDS Security certificates for a team
#   shell    the skeleton of the node executables' mains (bus options, signals)
#   monitor  `uavcov-monitor`
# setup.sh and isolated are scripts (README).
add_subdirectory(shell)
add_subdirectory(launch)
add_subdirectory(sweep)
add_subdirectory(plot)
add_subdirectory(certs)
add_subdirectory(cli)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(cli/test)
  add_subdirectory(shell/test)
endif()
add_subdirectory(monitor)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(sweep/test)
endif()
