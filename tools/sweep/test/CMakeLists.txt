# Unit tests of uavcov_sweep: the grid's shards and the merge of their CSVs and manifests.
add_executable(uavcov_sweep_tests
  sweep_shard_test.cpp
)
target_link_libraries(uavcov_sweep_tests PRIVATE uavcov_sweep GTest::gtest_main uavcov_warnings)
gtest_discover_tests(uavcov_sweep_tests)
