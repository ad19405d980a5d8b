// Shards of a sweep grid, its seed ranges, and joining shards' CSVs and manifests back into the
// whole sweep's.
#include "sweep.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace uavcov::tools {
namespace {

TEST(SweepShard, ParsesIOfN) {
  const SweepShard s = parse_sweep_shard("3/8");
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 8u);
  EXPECT_FALSE(s.whole());
  EXPECT_TRUE(parse_sweep_shard("1/1").whole());
  for (const char* bad : {"0/4", "5/4", "4", "1/0", "a/2", "-1/2", "1/2/3", "/2", " 1/2", "1.5/2"}) {
    EXPECT_THROW(parse_sweep_shard(bad), SweepSyntaxError) << bad;
  }
}

TEST(SweepShard, EveryRunIsInExactlyOneShardAndTheSharesDifferByOneAtMost) {
  // GIVEN grids of 1 to 40 runs cut into 1 to 9 shards
  for (std::size_t runs = 1; runs <= 40; ++runs) {
    for (std::uint64_t count = 1; count <= 9; ++count) {
      std::vector<int> holders(runs, 0);
      std::size_t smallest = runs, largest = 0;
      for (std::uint64_t index = 1; index <= count; ++index) {
        const SweepShard shard{index, count};
        std::size_t mine = 0;
        for (std::size_t r = 1; r <= runs; ++r) {
          if (shard.holds(r)) {
            ++holders[r - 1];
            ++mine;
          }
        }
        smallest = std::min(smallest, mine);
        largest = std::max(largest, mine);
      }
      // THEN each run has one holder, and the shards are as even as they can be
      for (std::size_t r = 0; r < runs; ++r) ASSERT_EQ(holders[r], 1) << runs << " runs, " << count << " shards";
      EXPECT_LE(largest - smallest, 1u) << runs << " runs, " << count << " shards";
    }
  }
  // Dealt round, not cut in blocks: shard 2 of 3 holds runs 2, 5, 8.
  const SweepShard two_of_three{2, 3};
  std::vector<std::size_t> held;
  for (std::size_t r = 1; r <= 9; ++r) {
    if (two_of_three.holds(r)) held.push_back(r);
  }
  EXPECT_EQ(held, (std::vector<std::size_t>{2, 5, 8}));
}

TEST(SweepSeeds, ParsesACountOrARange) {
  EXPECT_EQ(parse_sweep_seeds("10", 100), (SeedRange{1, 10}));
  EXPECT_EQ(parse_sweep_seeds("11:30", 100), (SeedRange{11, 30}));
  EXPECT_EQ(parse_sweep_seeds("7:7", 100), (SeedRange{7, 7}));
  EXPECT_EQ(parse_sweep_seeds("11:30", 100).count(), 20u);
  for (const char* bad : {"0", "0:3", "5:4", "", ":", "3:", ":3", "-1", "1.5", "a", "1:2:3", " 4",
                          "1:1000000000"}) {
    EXPECT_THROW(parse_sweep_seeds(bad, 100), SweepSyntaxError) << bad;
  }
  EXPECT_THROW(parse_sweep_seeds("1:101", 100), SweepSyntaxError);  // one seed over the limit
  EXPECT_NO_THROW(parse_sweep_seeds("2:101", 100));
}

TEST(SweepSeeds, EveryCombinationFliesEverySeedOfTheRange) {
  const std::vector<SweepPoint> points = sweep_points({{"uav.vmax", {"0.5", "1.0"}}}, {11, 13});
  ASSERT_EQ(points.size(), 6u);
  std::vector<std::uint64_t> seeds;
  for (const SweepPoint& p : points) seeds.push_back(p.seed);
  EXPECT_EQ(seeds, (std::vector<std::uint64_t>{11, 12, 13, 11, 12, 13}));
  EXPECT_EQ(points[3].values, (std::vector<std::string>{"1.0"}));
}

TEST(SweepSeeds, TheScenarioSeedCannotBeSetBesideThem) {
  // The sweep gives every run its seed: a --set seed=... would be overridden without a word.
  EXPECT_THROW(refuse_seed_override("seed"), SweepSyntaxError);
  EXPECT_NO_THROW(refuse_seed_override("seeds"));
  EXPECT_NO_THROW(refuse_seed_override("uav.vmax"));
  EXPECT_THROW(plan_sweep("unused.yaml", {"seed=4"}, {{"uav.vmax", {"0.5", "1.0"}}}, {1, 2}),
               SweepSyntaxError);
  EXPECT_THROW(plan_sweep("unused.yaml", {}, {{"seed", {"1", "2"}}}, {1, 2}), SweepSyntaxError);
}

const std::string kBase = "run,uav.vmax,seed,tau_s,error";

TEST(MergeSweepCsvs, JoinsRowsByRunAndTheUnionOfTargetColumns) {
  // GIVEN two shards of a 4-run grid; the first shard's runs saw targets 1 and 10, the second's
  // targets 1 and 2, and run 4 failed (no per-target values)
  const std::string a = kBase + ",tau_target_1_s,tau_target_10_s\n"
                                "1,0.5,1,9.000,,9.000,3.000\n"
                                "3,1.0,1,7.000,,7.000,1.000\n";
  const std::string b = kBase + ",tau_target_1_s,tau_target_2_s\n"
                                "2,0.5,2,8.000,,8.000,2.000\n"
                                "4,1.0,2,,boom;bang,,\n";
  // WHEN merged, in either order
  const std::string merged = merge_sweep_csvs({b, a}, {"b", "a"}, 4);
  // THEN the rows are in run order and the target columns in id order (2 before 10), empty
  // where a run has no such target: what sweep_csv writes for the four runs together
  EXPECT_EQ(merged, kBase + ",tau_target_1_s,tau_target_2_s,tau_target_10_s\n"
                            "1,0.5,1,9.000,,9.000,,3.000\n"
                            "2,0.5,2,8.000,,8.000,2.000,\n"
                            "3,1.0,1,7.000,,7.000,,1.000\n"
                            "4,1.0,2,,boom;bang,,,\n");
  EXPECT_EQ(merge_sweep_csvs({a, b}, {"a", "b"}, 4), merged);
}

TEST(MergeSweepCsvs, RefusesMissingDoubledOrForeignRuns) {
  const std::string a = kBase + "\n1,0.5,1,9.000,\n3,1.0,1,7.000,\n";
  const std::string b = kBase + "\n2,0.5,2,8.000,\n";
  EXPECT_THROW(merge_sweep_csvs({a, b}, {"a", "b"}, 4), SweepMergeError);   // run 4 missing
  EXPECT_THROW(merge_sweep_csvs({a, a, b}, {"a", "a2", "b"}, 3), SweepMergeError);  // twice
  EXPECT_THROW(merge_sweep_csvs({a, b}, {"a", "b"}, 2), SweepMergeError);   // run 3 not in a grid of 2
  const std::string other_columns = "run,uav.umax,seed,tau_s,error\n2,0.5,2,8.000,\n";
  EXPECT_THROW(merge_sweep_csvs({a, other_columns}, {"a", "o"}, 3), SweepMergeError);
  const std::string short_row = kBase + "\n2,0.5,2\n";
  EXPECT_THROW(merge_sweep_csvs({a, short_row}, {"a", "s"}, 3), SweepMergeError);
  EXPECT_EQ(merge_sweep_csvs({a, b}, {"a", "b"}, 3), kBase + "\n1,0.5,1,9.000,\n2,0.5,2,8.000,\n3,1.0,1,7.000,\n");
}

SweepManifest shard(std::uint64_t index, std::uint64_t count) {
  SweepManifest m;
  m.scenario = "fig9.yaml";
  m.scenario_digest = "0123456789abcdef";
  m.fixed_overrides = {"duration=60"};
  m.axes = {{"uav.vmax", {"0.5", "1.0"}}};
  m.seeds = {11, 12};
  m.shard = {index, count};
  m.grid_runs = 4;
  m.timings = {{index, 2, 0.5, 2, 4.0, "host"}};
  return m;
}

TEST(MergeSweepManifests, TheShardsOfOneSweepEachOnce) {
  const SweepManifest merged = merge_sweep_manifests({shard(2, 2), shard(1, 2)}, {"b", "a"});
  EXPECT_TRUE(merged.shard.whole());
  ASSERT_EQ(merged.timings.size(), 2u);
  EXPECT_EQ(merged.timings[0].index, 1u);
  EXPECT_EQ(merged.timings[1].index, 2u);
  EXPECT_THROW(merge_sweep_manifests({shard(1, 2)}, {"a"}), SweepMergeError);  // 2/2 missing
  EXPECT_THROW(merge_sweep_manifests({shard(1, 2), shard(1, 2)}, {"a", "b"}), SweepMergeError);
  EXPECT_THROW(merge_sweep_manifests({shard(1, 2), shard(2, 3)}, {"a", "b"}), SweepMergeError);
  SweepManifest other = shard(2, 2);
  other.scenario_digest = "fedcba9876543210";
  EXPECT_THROW(merge_sweep_manifests({shard(1, 2), other}, {"a", "b"}), SweepMergeError);
  other = shard(2, 2);
  other.axes[0].values.back() = "1.5";
  EXPECT_THROW(merge_sweep_manifests({shard(1, 2), other}, {"a", "b"}), SweepMergeError);
  other = shard(2, 2);
  other.seeds = {1, 2};  // as many seeds, but other ones
  EXPECT_THROW(merge_sweep_manifests({shard(1, 2), other}, {"a", "b"}), SweepMergeError);
  other = shard(2, 2);
  other.scenario = "/elsewhere/fig9.yaml";  // the same file on another machine: fine
  EXPECT_NO_THROW(merge_sweep_manifests({shard(1, 2), other}, {"a", "b"}));
}

TEST(SweepManifest, RoundTripsThroughItsJson) {
  const SweepManifest m = shard(1, 2);
  const SweepManifest back = parse_sweep_manifest(sweep_manifest_json(m), "test");
  EXPECT_EQ(back.scenario, m.scenario);
  EXPECT_EQ(back.scenario_digest, m.scenario_digest);
  EXPECT_EQ(back.fixed_overrides, m.fixed_overrides);
  ASSERT_EQ(back.axes.size(), 1u);
  EXPECT_EQ(back.axes[0].key, "uav.vmax");
  EXPECT_EQ(back.axes[0].values, m.axes[0].values);
  EXPECT_EQ(back.seeds, (SeedRange{11, 12}));
  EXPECT_EQ(back.grid_runs, 4u);
  EXPECT_EQ(back.shard.index, 1u);
  EXPECT_EQ(back.shard.count, 2u);
  ASSERT_EQ(back.timings.size(), 1u);
  EXPECT_EQ(back.timings[0].missions_per_s, 4.0);
  EXPECT_EQ(back.timings[0].host, "host");
  EXPECT_THROW(parse_sweep_manifest("{}", "empty"), SweepMergeError);
  // A manifest from before seed ranges ("seeds": N, no "first_seed") ran seeds 1..N.
  std::string old = sweep_manifest_json(m);
  const auto first = old.find("\"first_seed\"");
  ASSERT_NE(first, std::string::npos);
  old.erase(first, old.find('\n', first) - first + 1);
  EXPECT_EQ(parse_sweep_manifest(old, "old").seeds, (SeedRange{1, 2}));
  EXPECT_THROW(parse_sweep_manifest("not json", "text"), SweepMergeError);
}

}  // namespace
}  // namespace uavcov::tools
