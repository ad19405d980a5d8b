// The in-process runner: determinism, seeds, and what the report says.
#include "mission_runner.hpp"

#include "pursuit_selection.hpp"
#include "scenario_loader.hpp"
#include "terrain_factory.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace uavcov {
namespace {

using test::stationary_target;
using test::uav_at;

TargetSpec loop_target(TargetId id, std::vector<Vec2> points, double speed, double phase) {
  TargetSpec t;
  t.id = id;
  t.path.kind = PathKind::loop;
  t.path.points = std::move(points);
  t.speed = speed;
  t.phase = phase;
  t.speed_variation = 0.2;
  return t;
}

// Two UAVs, four moving targets in the paper's 100 m square, Algorithm 3, 120 s, with
// measurement errors, so that the seed matters.
Scenario team_scenario(std::uint64_t seed = 1) {
  Scenario s = test::paper_scenario(Algorithm::voronoi, 120.0);
  s.seed = seed;
  s.estimation.speed_error = 0.1;
  s.estimation.position_error = 0.3;
  s.uavs = {uav_at(1, Vec2(20.0, 20.0), 0.0), uav_at(2, Vec2(80.0, 80.0), kPi)};
  TargetSpec circle;
  circle.id = 3;
  circle.path.kind = PathKind::circle;
  circle.path.center = Vec2(70.0, 30.0);
  circle.path.radius = 15.0;
  circle.speed = 0.4;
  circle.speed_variation = 0.2;
  TargetSpec shuttle;
  shuttle.id = 4;
  shuttle.path.kind = PathKind::back_and_forth;
  shuttle.path.points = {Vec2(10.0, 90.0), Vec2(90.0, 90.0)};
  shuttle.speed = 0.5;
  shuttle.speed_variation = 0.2;
  s.targets = {loop_target(1, {Vec2(5.0, 5.0), Vec2(45.0, 5.0), Vec2(45.0, 45.0)}, 0.3, 0.0),
               loop_target(2, {Vec2(10.0, 60.0), Vec2(40.0, 60.0), Vec2(40.0, 80.0)}, 0.3, 0.5),
               circle, shuttle};
  return s;
}

MissionReport run(const Scenario& s) { return run_in_process(s, std::make_shared<FlatTerrain>()); }

void expect_same_visits(const MissionReport& a, const MissionReport& b) {
  ASSERT_EQ(a.visits.size(), b.visits.size());
  for (std::size_t i = 0; i < a.visits.size(); ++i) {
    EXPECT_EQ(a.visits[i].target, b.visits[i].target) << "visit " << i;
    EXPECT_EQ(a.visits[i].start, b.visits[i].start) << "visit " << i;
    EXPECT_EQ(a.visits[i].end, b.visits[i].end) << "visit " << i;
    EXPECT_EQ(a.visits[i].uavs, b.visits[i].uavs) << "visit " << i;
  }
}

void expect_same_trajectories(const MissionReport& a, const MissionReport& b) {
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    const TrajectoryRow& x = a.trajectories[i];
    const TrajectoryRow& y = b.trajectories[i];
    ASSERT_EQ(x.time, y.time) << "row " << i;
    ASSERT_EQ(x.is_uav, y.is_uav) << "row " << i;
    ASSERT_EQ(x.id, y.id) << "row " << i;
    ASSERT_EQ(x.position, y.position) << "row " << i;  // bit-identical, not "close"
    ASSERT_EQ(x.heading, y.heading) << "row " << i;
    ASSERT_EQ(x.speed, y.speed) << "row " << i;
    ASSERT_EQ(x.pursuit, y.pursuit) << "row " << i;
    ASSERT_EQ(x.mode, y.mode) << "row " << i;
  }
}

TEST(MissionRunner, TwoRunsOfTheSameScenarioAreIdentical) {
  const MissionReport a = run(team_scenario());
  const MissionReport b = run(team_scenario());
  ASSERT_FALSE(a.visits.empty());
  expect_same_visits(a, b);
  expect_same_trajectories(a, b);
  EXPECT_EQ(a.max_revisit, b.max_revisit);
  EXPECT_EQ(a.max_claimed_revisit, b.max_claimed_revisit);
}

TEST(MissionRunner, RosterOrderDoesNotMatter) {
  Scenario swapped = team_scenario();
  std::swap(swapped.uavs[0], swapped.uavs[1]);
  const MissionReport a = run(team_scenario());
  const MissionReport b = run(swapped);
  expect_same_visits(a, b);
  EXPECT_EQ(a.max_revisit, b.max_revisit);
}

TEST(MissionRunner, ADifferentSeedChangesTheRun) {
  const MissionReport a = run(team_scenario(1));
  const MissionReport b = run(team_scenario(2));
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  std::size_t uav_rows_differing = 0;
  std::size_t target_rows_differing = 0;
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    if (a.trajectories[i].position == b.trajectories[i].position) continue;
    if (a.trajectories[i].is_uav) {
      ++uav_rows_differing;
    } else {
      ++target_rows_differing;
    }
  }
  // The truth moves differently (seeded speed fluctuation) and so do the UAVs (seeded
  // measurement errors feed their predictions).
  EXPECT_GT(target_rows_differing, 0u);
  EXPECT_GT(uav_rows_differing, 0u);
  bool visits_differ = a.visits.size() != b.visits.size();
  for (std::size_t i = 0; !visits_differ && i < a.visits.size(); ++i) {
    visits_differ = a.visits[i].start != b.visits[i].start || a.visits[i].end != b.visits[i].end ||
                    a.visits[i].target != b.visits[i].target;
  }
  EXPECT_TRUE(visits_differ);
}

TEST(MissionRunner, OneUavOverAParkedTargetHasNoRevisitGap) {
  // The target sits under the UAV from t = 0: covered at every tick, tau = 0.
  Scenario s = test::paper_scenario(Algorithm::single_uav, 30.0);
  s.uavs = {uav_at(1, Vec2(50.0, 50.0))};
  s.targets = {stationary_target(1, Vec2(50.0, 50.0))};
  const MissionReport r = run(s);
  EXPECT_EQ(r.max_revisit, 0.0);
  EXPECT_TRUE(r.gaps.empty());
  // What the UAV claims ends one tick early (the last state carries the frame before it).
  EXPECT_LE(r.max_claimed_revisit, s.dt + 1e-9);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_EQ(r.targets[0].truth.visits, 1);
  ASSERT_TRUE(r.targets[0].truth.first_visit.has_value());
  EXPECT_EQ(*r.targets[0].truth.first_visit, 0.0);
  ASSERT_EQ(r.visits.size(), 1u);
  EXPECT_EQ(r.visits[0].start, 0.0);
  EXPECT_DOUBLE_EQ(r.visits[0].end, 30.0);
  EXPECT_EQ(r.visits[0].uavs, (std::vector<UavId>{1}));
}

TEST(MissionRunner, ReportedTauIsTheLargestGap) {
  const Scenario s = team_scenario();
  const MissionReport r = run(s);
  EXPECT_EQ(r.runner, "in-process");
  EXPECT_EQ(r.ticks_recorded, s.tick_count() + 1);  // ticks 0 .. 1200
  EXPECT_TRUE(r.ticks_missed.empty());
  EXPECT_DOUBLE_EQ(r.observed_to, 120.0);
  ASSERT_FALSE(r.gaps.empty());
  double largest_gap = 0.0;
  for (const Gap& g : r.gaps) largest_gap = std::max(largest_gap, g.length());
  double largest_tau_j = 0.0;
  for (const TargetReport& t : r.targets) largest_tau_j = std::max(largest_tau_j, t.truth.max_gap);
  EXPECT_GT(r.max_revisit, 0.0);
  EXPECT_EQ(r.max_revisit, largest_gap);
  EXPECT_EQ(r.max_revisit, largest_tau_j);
  EXPECT_LE(r.max_revisit, s.duration);
  ASSERT_EQ(r.uavs.size(), 2u);
  EXPECT_GT(r.uavs[0].distance, 0.0);
}

TEST(MissionRunner, TeammatesDoNotPursueTheSameTargetForMoreThanATick) {
  // Two UAVs side by side (10 m apart) would, on their own, chase the same targets. Sharing
  // their states, they can pick the same target only in the same tick (messages cross), and the
  // one that must let go sees it at the next tick: never two ticks running.
  for (Algorithm algorithm : {Algorithm::gamma_matrix, Algorithm::voronoi}) {
    Scenario s = team_scenario();
    s.algorithm = algorithm;
    s.uavs = {uav_at(1, Vec2(45.0, 50.0), 0.0), uav_at(2, Vec2(55.0, 50.0), 0.0)};
    const MissionReport r = run(s);
    std::vector<TargetId> pursuit_of_1;
    std::vector<TargetId> pursuit_of_2;
    for (const TrajectoryRow& row : r.trajectories) {
      if (!row.is_uav) continue;
      (row.id == 1 ? pursuit_of_1 : pursuit_of_2).push_back(row.pursuit);
    }
    ASSERT_EQ(pursuit_of_1.size(), pursuit_of_2.size());
    int run_length = 0;
    int longest = 0;
    int pursued = 0;
    for (std::size_t k = 0; k < pursuit_of_1.size(); ++k) {
      const bool same = pursuit_of_1[k] != kNoTarget && pursuit_of_1[k] == pursuit_of_2[k];
      run_length = same ? run_length + 1 : 0;
      longest = std::max(longest, run_length);
      if (pursuit_of_1[k] != kNoTarget) ++pursued;
    }
    EXPECT_LE(longest, 1) << to_string(algorithm);
    EXPECT_GT(pursued, 0) << to_string(algorithm);
  }
}

TEST(MissionRunner, EachUavClaimsWhatItsOwnCameraSaw) {
  // Without faults the claims (observations carried in the UAV states) are the world's coverage,
  // one tick late: frame k reaches the report with the states of tick k + 1, and there is no
  // frame of the last tick. So per target the claimed record equals the truth except for that
  // last tick: the same visits (or one fewer, if a visit starts on the last tick), the same first
  // visit, gaps within one tick.
  const Scenario s = team_scenario();
  const MissionReport r = run(s);
  ASSERT_EQ(r.targets.size(), 4u);
  int claimed_visits = 0;
  for (const TargetReport& t : r.targets) {
    EXPECT_GE(t.claimed.visits, t.truth.visits - 1) << "target " << t.truth.id;
    EXPECT_LE(t.claimed.visits, t.truth.visits) << "target " << t.truth.id;
    if (t.truth.first_visit && *t.truth.first_visit < r.observed_to) {
      ASSERT_TRUE(t.claimed.first_visit.has_value()) << "target " << t.truth.id;
      EXPECT_EQ(*t.claimed.first_visit, *t.truth.first_visit) << "target " << t.truth.id;
    }
    EXPECT_NEAR(t.claimed.max_gap, t.truth.max_gap, s.dt + 1e-9) << "target " << t.truth.id;
    claimed_visits += t.claimed.visits;
  }
  EXPECT_GT(claimed_visits, 0);
  EXPECT_NEAR(r.max_claimed_revisit, r.max_revisit, s.dt + 1e-9);
}

// run_in_process hands the world's coverage count to the monitor (MonitorConfig::coverage_of):
// the report must be the one of a monitor that counts every tick itself, as its own process
// does. Figure 11 flies over terrain, where the count looks along the line of sight.
TEST(MissionRunner, TheWorldsCoverageCountIsTheOneTheMonitorWouldMake) {
  const Scenario s =
      load_scenario_file(std::string(UAVCOV_SCENARIO_DIR) + "/fig11.yaml", {"duration=150"});
  const auto terrain = make_terrain(s);
  const MissionReport shared = run_in_process(s, terrain);
  InProcessOptions own_count;
  own_count.shared_coverage = false;
  const MissionReport counted = run_in_process(s, terrain, own_count);
  ASSERT_FALSE(shared.visits.empty());
  expect_same_visits(shared, counted);
  expect_same_trajectories(shared, counted);
  EXPECT_EQ(shared.max_revisit, counted.max_revisit);
  EXPECT_EQ(shared.occluded_moments, counted.occluded_moments);
  EXPECT_EQ(shared.ticks_recorded, counted.ticks_recorded);
  ASSERT_EQ(shared.gaps.size(), counted.gaps.size());
  for (std::size_t i = 0; i < shared.gaps.size(); ++i) {
    EXPECT_EQ(shared.gaps[i].start, counted.gaps[i].start) << "gap " << i;
    EXPECT_EQ(shared.gaps[i].end, counted.gaps[i].end) << "gap " << i;
  }
}

}  // namespace
}  // namespace uavcov
