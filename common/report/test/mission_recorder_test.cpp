// The recorder's per-tick sums and its two ways in: counting coverage itself, or taking the
// world's (issue 19: the in-process loop need not count it twice).
#include "mission_report.hpp"

#include "test_support.hpp"
#include "world_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace uavcov {
namespace {

using test::stationary_target;
using test::uav_at;

// Two UAVs and two still targets, 10 s at dt = 0.1: target 1 at (10, 10), target 2 at (90, 85).
Scenario two_by_two() {
  Scenario s = test::paper_scenario(Algorithm::voronoi, 10.0);
  s.uavs = {uav_at(1, Vec2(10.0, 50.0)), uav_at(2, Vec2(90.0, 50.0))};
  s.targets = {stationary_target(1, Vec2(10.0, 10.0)), stationary_target(2, Vec2(90.0, 85.0))};
  return s;
}

// Scripted states: UAV 1 flies north at 1 m/s from (10, 50), away from target 1 (40 m off at
// first): it never sees it. UAV 2 flies north from (90, 50) at 2 m/s: target 2 comes within
// R = 20 m once UAV 2 is past (90, 65), at t = 7.5 s (exactly 20 m, which tan(pi/4) rounded just
// below 1 leaves outside), so it is seen from t = 7.6 s to the end.
// Pursuit: UAV 1 pursues 1 throughout (one switch, the first choice), UAV 2 pursues 2 then 1
// from t = 5 s (two switches) and holds (avoiding) from t = 8 s.
std::vector<UavState> states_at(Tick k) {
  const double t = 0.1 * static_cast<double>(k);
  UavState a;
  a.uav = 1;
  a.tick = k;
  a.time = t;
  a.position = Vec2(10.0, 50.0 + t);
  a.heading = Vec2(0.0, 1.0);
  a.speed = 1.0;
  a.pursuit = 1;
  a.mode = UavMode::pursuing;
  UavState b = a;
  b.uav = 2;
  b.position = Vec2(90.0, 50.0 + 2.0 * t);
  b.speed = 2.0;
  b.pursuit = t < 5.0 - 1e-9 ? 2 : 1;
  b.mode = t < 8.0 - 1e-9 ? UavMode::pursuing : UavMode::avoiding;
  return {a, b};
}

MissionReport record_all(bool give_coverage, RecorderOptions options = {}) {
  const Scenario s = two_by_two();
  const auto terrain = std::make_shared<FlatTerrain>();
  const WorldSim world(s, terrain);
  MissionRecorder recorder(s, terrain, 0, options);
  const Tick last = s.tick_count();
  for (Tick k = 0; k <= last; ++k) {
    const std::vector<TargetTruth> truth = world.truth(k);
    const std::vector<UavState> states = states_at(k);
    if (give_coverage) {
      const std::vector<UavPosition> positions = {{1, states[0].position}, {2, states[1].position}};
      recorder.record(k, truth, states, compute_coverage(s.camera, *terrain, truth, positions));
    } else {
      recorder.record(k, truth, states);
    }
  }
  return recorder.finish(last, "test");
}

TEST(MissionRecorder, SumsEveryUavsDistanceSwitchesAndHolding) {
  // GIVEN 10 s of the scripted states above
  const MissionReport r = record_all(false);
  // THEN the sums are the hand-derived ones
  ASSERT_EQ(r.uavs.size(), 2u);
  EXPECT_EQ(r.uavs[0].id, 1);
  EXPECT_EQ(r.uavs[1].id, 2);
  EXPECT_NEAR(r.uavs[0].distance, 10.0, 1e-9);  // 1 m/s for 10 s
  EXPECT_NEAR(r.uavs[1].distance, 20.0, 1e-9);
  EXPECT_EQ(r.uavs[0].pursuit_switches, 1);
  EXPECT_EQ(r.uavs[1].pursuit_switches, 2);
  EXPECT_NEAR(r.uavs[0].hold_time, 0.0, 1e-12);
  // 21 avoiding states (8.0 s ... 10.0 s), each counting the 0.1 s that ends at it
  EXPECT_NEAR(r.uavs[1].hold_time, 2.1, 1e-9);
  EXPECT_EQ(r.uavs[0].states, 101);
  EXPECT_EQ(*r.uavs[1].last_state_time, 10.0);
  // 80 m apart at t = 0, and farther every tick after
  ASSERT_TRUE(r.min_separation);
  EXPECT_DOUBLE_EQ(*r.min_separation, 80.0);
  ASSERT_EQ(r.visits.size(), 1u);
  EXPECT_EQ(r.visits[0].target, 2);
  EXPECT_NEAR(r.visits[0].start, 7.6, 1e-9);
  EXPECT_NEAR(r.visits[0].end, 10.0, 1e-9);
  EXPECT_EQ(r.visits[0].uavs, (std::vector<UavId>{2}));
  EXPECT_NEAR(r.max_revisit, 10.0, 1e-9);  // target 1, never seen
  // one row per entity per tick
  EXPECT_EQ(r.trajectories.size(), 101u * 4u);
  EXPECT_DOUBLE_EQ(r.trajectories[0].heading, kPi / 2.0);
}

TEST(MissionRecorder, TheWorldsCoverageGivesTheSameReport) {
  const MissionReport own = record_all(false);
  const MissionReport given = record_all(true);
  EXPECT_EQ(own.max_revisit, given.max_revisit);
  ASSERT_EQ(own.visits.size(), given.visits.size());
  for (std::size_t i = 0; i < own.visits.size(); ++i) {
    EXPECT_EQ(own.visits[i].target, given.visits[i].target);
    EXPECT_EQ(own.visits[i].start, given.visits[i].start);
    EXPECT_EQ(own.visits[i].end, given.visits[i].end);
    EXPECT_EQ(own.visits[i].uavs, given.visits[i].uavs);
  }
  ASSERT_EQ(own.gaps.size(), given.gaps.size());
  for (std::size_t i = 0; i < own.gaps.size(); ++i) {
    EXPECT_EQ(own.gaps[i].start, given.gaps[i].start);
    EXPECT_EQ(own.gaps[i].end, given.gaps[i].end);
  }
}

TEST(MissionRecorder, WithoutTrajectoriesOnlyTheRowsAreMissing) {
  RecorderOptions no_rows;
  no_rows.trajectories = false;
  const MissionReport all = record_all(false);
  const MissionReport lean = record_all(false, no_rows);
  EXPECT_TRUE(lean.trajectories.empty());
  EXPECT_EQ(lean.max_revisit, all.max_revisit);
  EXPECT_EQ(lean.visits.size(), all.visits.size());
  EXPECT_EQ(lean.gaps.size(), all.gaps.size());
  ASSERT_EQ(lean.uavs.size(), all.uavs.size());
  for (std::size_t i = 0; i < lean.uavs.size(); ++i) {
    EXPECT_EQ(lean.uavs[i].distance, all.uavs[i].distance);
    EXPECT_EQ(lean.uavs[i].pursuit_switches, all.uavs[i].pursuit_switches);
  }
}

}  // namespace
}  // namespace uavcov
