# Scenario files (YAML), elevation files (ESRI ASCII grids, GeoTIFF through GDAL) and the terrain
# a scenario asks for; the embedded default mission.

# The embedded default mission, generated into the build tree from the shipped scenario.
set(UAVCOV_DEFAULT_MISSION_FILE ${PROJECT_SOURCE_DIR}/scenarios/fig9.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${UAVCOV_DEFAULT_MISSION_FILE})
file(READ ${UAVCOV_DEFAULT_MISSION_FILE} UAVCOV_DEFAULT_MISSION)
configure_file(default_mission.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_mission.cpp @ONLY)

add_library(uavcov_input STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/default_mission.cpp
  elevation_raster.cpp
  geotiff_io.cpp
  input_file.cpp
  scenario_loader.cpp
  terrain_factory.cpp
)
target_include_directories(uavcov_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_input PUBLIC uavcov_world PRIVATE uavcov_warnings yaml-cpp)
# GeoTIFF elevation files are read through GDAL, in geotiff_io.cpp only, which loads it (by its
# soname) when a raster is first read or written: linked, GDAL's hundred libraries were relocated
# at every start of every uavcov program (docs/benchmarks.md). Its headers only at build time.
find_package(GDAL CONFIG REQUIRED)
target_include_directories(uavcov_input PRIVATE
  $<TARGET_PROPERTY:GDAL::GDAL,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(uavcov_input PRIVATE
  UAVCOV_GDAL_LIBRARY="$<TARGET_SONAME_FILE_NAME:GDAL::GDAL>")
target_link_libraries(uavcov_input PRIVATE ${CMAKE_DL_LIBS})
