// Unknown target paths at mission level: the UAVs lose targets, search, and find them again.
#include "briefing.hpp"
#include "mission_runner.hpp"
#include "scenario_loader.hpp"
#include "terrain_factory.hpp"
#include "test_support.hpp"
#include "uav_agent.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace uavcov {
namespace {

MissionReport run_shipped(const std::string& name, std::uint64_t seed) {
  Scenario s = load_scenario_file(std::string(UAVCOV_SCENARIO_DIR) + "/" + name);
  s.seed = seed;
  return run_in_process(s, make_terrain(s));
}

TEST(UnknownPaths, AUavThatFindsNothingAtThePredictionSearches) {
  // GIVEN unknown paths, a UAV at (20, 50) and a target briefed parked at (70, 50)
  // WHEN the camera never shows it
  // THEN the UAV pursues it until the prediction is under its footprint, then searches; the
  //      search ends as soon as the target is seen.
  Scenario s = test::paper_scenario(Algorithm::voronoi, 200.0);
  s.estimation.paths_known = false;
  s.uavs.push_back(test::uav_at(1, Vec2(20.0, 50.0)));
  s.targets.push_back(test::stationary_target(1, Vec2(70.0, 50.0)));
  const Mission mission = make_mission(s);
  UavAgent agent(mission, 1);
  std::vector<UavState> team{agent.initial_state()};
  Tick k = 0;
  UavMode mode = UavMode::idle;
  for (; k < 1000 && mode != UavMode::searching; ++k) {
    CameraFrame frame{1, k, s.time_of(k), {}, 0};
    team = {agent.step(frame, team)};
    mode = team[0].mode;
  }
  ASSERT_EQ(mode, UavMode::searching);
  EXPECT_EQ(team[0].pursuit, 1);
  // It was over the prediction when it declared the loss (footprint R = 20: within R / 2).
  EXPECT_LE((agent.state().position - Vec2(70.0, 50.0)).norm(), 10.0 + 1.0);
  ASSERT_NE(agent.search(), nullptr);
  EXPECT_EQ(agent.search()->pattern().waypoints.front(), Vec2(70.0, 50.0));
  // Searching, it leaves the prediction to fly the pattern.
  for (int i = 0; i < 450; ++i, ++k) {
    team = {agent.step({1, k, s.time_of(k), {}, 0}, team)};
    EXPECT_EQ(team[0].mode, UavMode::searching);
  }
  EXPECT_GT(agent.search()->next_index(), 1u);
  // Seen: the search ends.
  CameraFrame seen{1, k, s.time_of(k), {{1, s.time_of(k), Vec2(80.0, 50.0), Vec2::Zero()}}, 0};
  team = {agent.step(seen, team)};
  EXPECT_NE(team[0].mode, UavMode::searching);
  EXPECT_EQ(agent.search(), nullptr);
}

TEST(UnknownPaths, KnownPathsNeverSearch) {
  const MissionReport r = run_shipped("fig9.yaml", 1);
  EXPECT_TRUE(r.paths_known);
  EXPECT_EQ(r.loss_summary.losses, 0);
}

void expect_every_loss_found(const MissionReport& r, const std::string& what) {
  EXPECT_FALSE(r.paths_known) << what;
  EXPECT_EQ(r.loss_summary.never_found, 0) << what;
  EXPECT_EQ(r.loss_summary.found, r.loss_summary.losses) << what;
  for (const TargetLoss& l : r.losses) {
    ASSERT_TRUE(l.found.has_value()) << what;
    EXPECT_GE(*l.found, l.start) << what;
    EXPECT_NEAR(l.search_time, *l.found - l.start, 1e-9) << what;
  }
  // Every target was seen more than once in 500 s.
  for (const TargetReport& t : r.targets) EXPECT_GT(t.truth.visits, 1) << what << " target " << t.truth.id;
}

TEST(UnknownPaths, EveryLossOnTheShippedScenariosIsFoundAgain) {
  // The paper's footprint (R = 20 m) against targets of 0.15-0.28 m/s: the Kalman prediction
  // rarely misses on figure 9's paths; random walks and roads lose targets more often.
  int losses = 0;
  for (std::uint64_t seed : {1u, 2u}) {
    const MissionReport r = run_shipped("unknown_fig9.yaml", seed);
    expect_every_loss_found(r, "unknown_fig9 seed " + std::to_string(seed));
    losses += r.loss_summary.losses;
  }
  for (const auto& [name, seeds] : {std::pair{"random_walk.yaml", std::vector<std::uint64_t>{1, 4, 5}},
                                     std::pair{"roads.yaml", std::vector<std::uint64_t>{1, 5}}}) {
    for (std::uint64_t seed : seeds) {
      const MissionReport r = run_shipped(name, seed);
      expect_every_loss_found(r, std::string(name) + " seed " + std::to_string(seed));
      losses += r.loss_summary.losses;
    }
  }
  // Targets were lost on these runs (so the searches above were exercised), and each search
  // found its target within a minute.
  EXPECT_GE(losses, 3);
}

TEST(UnknownPaths, ARunWithUnknownPathsIsDeterministic) {
  const MissionReport a = run_shipped("random_walk.yaml", 3);
  const MissionReport b = run_shipped("random_walk.yaml", 3);
  ASSERT_EQ(a.losses.size(), b.losses.size());
  for (std::size_t i = 0; i < a.losses.size(); ++i) {
    EXPECT_EQ(a.losses[i].start, b.losses[i].start);
    EXPECT_EQ(a.losses[i].found, b.losses[i].found);
  }
  EXPECT_EQ(a.max_revisit, b.max_revisit);
}

}  // namespace
}  // namespace uavcov
