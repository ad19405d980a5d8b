# Writes the gzipped man page of one executable from its --help (help2man); for `uavcov`, each
# subcommand's --help follows in a section of its own. Run by CMakeLists.txt as
#   cmake -DHELP2MAN=... -DPROGRAM=<executable> -DVERSION=... -DSUMMARY="..." \
#         [-DCOMMANDS=sim,run,...] -DOUTPUT=<page>.1.gz -P man_page.cmake
foreach(var HELP2MAN PROGRAM VERSION SUMMARY OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "man_page.cmake: -D${var}=... is required")
  endif()
endforeach()

cmake_path(GET OUTPUT PARENT_PATH folder)
cmake_path(GET OUTPUT STEM LAST_ONLY page)  # name.1
set(include_args)
string(REPLACE "," ";" COMMANDS "${COMMANDS}")
if(COMMANDS)
  # The subcommands' help as preformatted roff: backslashes escaped, and a line starting with
  # '.' or "'" guarded so that roff does not take it for a request.
  set(text "[COMMANDS]\n")
  foreach(command IN LISTS COMMANDS)
    execute_process(COMMAND ${PROGRAM} ${command} --help
                    OUTPUT_VARIABLE help RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "${PROGRAM} ${command} --help exited with ${status}")
    endif()
    string(REPLACE "\\" "\\e" help "${help}")
    string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
    string(APPEND text ".SS \"${command}\"\n.nf\n${help}\n.fi\n")
  endforeach()
  file(WRITE ${folder}/${page}.include "${text}")
  set(include_args --include=${folder}/${page}.include)
endif()

execute_process(
  COMMAND ${HELP2MAN} --no-info --version-string=${VERSION} --name=${SUMMARY} ${include_args}
          --output=${folder}/${page} ${PROGRAM}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man ${PROGRAM} failed (${status})")
endif()
# -9 -n as Debian wants its man pages: best compression, no name or time stamp in the header.
execute_process(COMMAND gzip -9 -n -f ${folder}/${page} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gzip ${folder}/${page} failed (${status})")
endif()
