# What `cmake --install` and the Debian package hold (GNUInstallDirs):
#   bin/                      uavcov, uavcov-world, uavcov-uav, uavcov-monitor
#   share/uavcov/scenarios/   the shipped scenarios and the DEM
#   share/uavcov/plot/        the plotting script
#   share/uavcov/idl/         the wire types
#   share/man/man1/           a man page per executable, from its --help (help2man)
#   share/doc/uavcov/         README.md and docs/
# and the package itself: `cpack -G DEB` (or the `package` target) writes
# uavcov_<version>_amd64.deb into the build folder, its Depends from dpkg-shlibdeps.
install(TARGETS uavcov uavcov-world uavcov-uav uavcov-monitor)

uavcov_ship(${PROJECT_SOURCE_DIR}/scenarios scenarios)
uavcov_ship(${PROJECT_SOURCE_DIR}/tools/plot/uavcov_plot.py plot/uavcov_plot.py)
uavcov_ship(${PROJECT_SOURCE_DIR}/idl/uavcov.idl idl/uavcov.idl)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

option(UAVCOV_MAN_PAGES "Make man pages from the executables' --help (needs help2man)" ON)
if(UAVCOV_MAN_PAGES)
  find_program(HELP2MAN help2man REQUIRED)
  set(man_folder ${CMAKE_CURRENT_BINARY_DIR}/man1)
  set(pages)
  # NAME COMMANDS SUMMARY: the page of executable NAME; COMMANDS, its subcommands (a,b,...).
  macro(uavcov_man_page name commands summary)
    add_custom_command(
      OUTPUT ${man_folder}/${name}.1.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${man_folder}
      COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN} -DPROGRAM=$<TARGET_FILE:${name}>
              -DVERSION=${PROJECT_VERSION} "-DSUMMARY=${summary}" "-DCOMMANDS=${commands}"
              -DOUTPUT=${man_folder}/${name}.1.gz -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
      DEPENDS ${name} ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
      COMMENT "man page of ${name}"
      VERBATIM)
    list(APPEND pages ${man_folder}/${name}.1.gz)
  endmacro()
  uavcov_man_page(uavcov "sim,check,run,figure,sweep,replay,report,certs,compose"
                  "fly, simulate, check and report UAV missions over moving targets")
  uavcov_man_page(uavcov-world ""
                  "the world of a uavcov mission: clock, targets, terrain and cameras")
  uavcov_man_page(uavcov-uav "" "one UAV of a uavcov team")
  uavcov_man_page(uavcov-monitor ""
                  "revisit statistics and the report of a uavcov mission, from the bus")
  add_custom_target(uavcov_man_pages ALL DEPENDS ${pages})
  install(FILES ${pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# The Debian package. Depends: the shared libraries' packages found by dpkg-shlibdeps, and what
# the executables start: python3-matplotlib (plots), fastdds-tools (`fastdds discovery`, and
# `fastdds shm clean` before a run), openssl (`uavcov certs`) and libgdal32 (GeoTIFF terrain:
# common/input loads GDAL when it reads one, so dpkg-shlibdeps does not see it). python3-munkres, first, only
# steers apt: matplotlib's python3-fonttools wants "python3-scipy | python3-munkres", and apt
# takes the first unless the second is already chosen; scipy pulls g++, Boost's headers and 57
# more packages through pythran. With munkres named first, a clean Debian 12 gets 167 packages.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME uavcov)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "UAV teams covering moving ground targets, as processes over Fast DDS")
set(CPACK_PACKAGE_DESCRIPTION
    "A team of UAVs with downward cameras flies over moving ground targets so that every target
is seen again as soon as possible: every UAV its own process, a world process simulating the
targets, the terrain and the cameras, and a monitor computing the revisit statistics, over
Fast DDS. Includes the paper's scenarios, an in-process simulator, sweeps and plots.")
set(CPACK_PACKAGE_CONTACT "uavcov maintainers <uavcov@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # uavcov_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-munkres, python3-matplotlib, fastdds-tools, openssl, libgdal32")
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR})
include(CPack)
