# Google Benchmarks of the kernels in common/ (built when UAVCOV_BUILD_BENCHMARKS is on).
add_executable(uavcov_kernels_bench
  agent_step_bench.cpp
  mission_loop_bench.cpp
  terrain_visibility_bench.cpp
)
target_link_libraries(uavcov_kernels_bench PRIVATE uavcov_nodes uavcov_input benchmark::benchmark uavcov_warnings)
# The loop benchmark flies the shipped scenarios.
target_compile_definitions(uavcov_kernels_bench PRIVATE UAVCOV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# The monitor's recording (tools/record), per sample; bench/record.sh measures whole runs.
add_executable(uavcov_record_bench
  record_bench.cpp
)
target_link_libraries(uavcov_record_bench PRIVATE uavcov_record benchmark::benchmark uavcov_warnings)

# A lockstep clock sample on the wire (idl/wire_convert), per sample: what each UAV and the
# monitor do with every tick's clock, and what the world does to write it.
add_executable(uavcov_wire_bench
  wire_bench.cpp
)
target_link_libraries(uavcov_wire_bench PRIVATE uavcov_wire uavcov_input benchmark::benchmark uavcov_warnings)
