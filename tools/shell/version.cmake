# Writes uavcov_version.hpp at build time (cmake -P): the CMake project version, and what
# `git describe` says of the source tree when it is a git checkout (empty otherwise, as in a
# container build from a copied tree). The file is rewritten only when its text changes, so a
# build without a new commit recompiles nothing.
#   -DSOURCE_DIR=... -DOUTPUT=.../uavcov_version.hpp -DPROJECT_VERSION=x.y.z
set(describe "")
find_program(GIT git)
if(GIT)
  execute_process(
    COMMAND ${GIT} -C ${SOURCE_DIR} describe --tags --always --dirty
    OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET RESULT_VARIABLE failed)
  if(failed)
    set(describe "")
  endif()
endif()
set(text "#pragma once
// Generated at build time by tools/shell/version.cmake; never edit or commit it.
namespace uavcov {
inline constexpr const char* kVersion = \"${PROJECT_VERSION}\";  // CMakeLists.txt's project()
inline constexpr const char* kGitDescribe = \"${describe}\";  // empty outside a git checkout
}  // namespace uavcov
")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
