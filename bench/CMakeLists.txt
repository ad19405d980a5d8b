# Google Benchmarks of the kernels in common/ (built when UAVCOV_BUILD_BENCHMARKS is on).
add_executable(uavcov_kernels_bench
  agent_step_bench.cpp
  mission_loop_bench.cpp
  terrain_visibility_bench.cpp
)
target_link_libraries(uavcov_kernels_bench PRIVATE uavcov_nodes uavcov_input benchmark::benchmark uavcov_warnings)
# The loop benchmark flies the shipped scenarios.
target_compile_definitions(uavcov_kernels_bench PRIVATE UAVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
