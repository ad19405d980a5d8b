# Where the executables find what uavcov ships: share/uavcov/ beside their bin/ folder, in the
# build tree as in an installed prefix (the files are listed in tools/package).
add_library(uavcov_resources STATIC
  resources.cpp
)
target_include_directories(uavcov_resources PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(uavcov_resources PUBLIC cxx_std_20)
target_compile_definitions(uavcov_resources PRIVATE UAVCOV_DATA_FROM_BIN="${UAVCOV_DATA_FROM_BIN}")
target_link_libraries(uavcov_resources PRIVATE uavcov_warnings)
if(UAVCOV_BUILD_TESTS)
  add_subdirectory(test)
endif()
