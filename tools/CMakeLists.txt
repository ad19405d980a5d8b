# The front door and what it is built from, one folder a job:
#   cli        `uavcov`: sim, run, check, figure, paper, sweep, replay, report, certs, compose
#   launch     the launcher of `uavcov run`: child processes, their output, the console
#   sweep      many in-process missions at once, and the sweep grid
#   plot       the plotting script and how it is called
#   certs      DDS Security certificates for a team
#   compose    the compose file of a swarm, one container per process
#   shell      the skeleton of the node executables' mains (bus options, signals)
#   mcap       MCAP recordings: the writer and reader of the file format
#   record     recordings of the bus in the monitor, and their replay (`uavcov replay`)
#   foxglove   the monitor's live view: a Foxglove WebSocket server and what it publishes
#   monitor    `uavcov-monitor`
#   resources  where the executables find the shipped files (share/uavcov/ beside bin/)
#   package    the install rules, the man pages and the Debian package (CPack)
# setup.sh and isolated are scripts (README).
add_subdirectory(resources)
add_subdirectory(mcap)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(mcap/test)
endif()
add_subdirectory(shell)
add_subdirectory(record)
add_subdirectory(foxglove)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(foxglove/test)
endif()
add_subdirectory(launch)
add_subdirectory(sweep)
add_subdirectory(plot)
add_subdirectory(certs)
add_subdirectory(compose)
add_subdirectory(cli)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(cli/test)
  add_subdirectory(shell/test)
endif()
add_subdirectory(monitor)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(sweep/test)
endif()
add_subdirectory(package)
