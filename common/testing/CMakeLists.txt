# Builders of scenarios in code, shared by the unit tests of every layer.
add_library(uavcov_testing INTERFACE)
target_include_directories(uavcov_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavcov_testing INTERFACE uavcov_model)
