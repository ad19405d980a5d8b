# uavcov must not load GDAL when it starts (common/input loads it for a GeoTIFF only): linked,
# its hundred libraries' relocations were a third of a short `uavcov sim` (docs/benchmarks.md).
# cmake -DBINARY=path/to/uavcov -P no_gdal_at_start.cmake
if(NOT EXISTS "${BINARY}")
  message(FATAL_ERROR "no such executable: '${BINARY}'")
endif()
file(GET_RUNTIME_DEPENDENCIES
  EXECUTABLES "${BINARY}"
  RESOLVED_DEPENDENCIES_VAR resolved
  UNRESOLVED_DEPENDENCIES_VAR unresolved)
list(LENGTH resolved count)
if(count LESS 3)
  message(FATAL_ERROR "${BINARY}: only ${count} libraries resolved; cannot tell what it loads")
endif()
foreach(library IN LISTS resolved unresolved)
  if(library MATCHES "libgdal")
    message(FATAL_ERROR "${BINARY} loads ${library} at start-up")
  endif()
endforeach()
message(STATUS "${BINARY}: ${count} libraries at start-up, no GDAL")
