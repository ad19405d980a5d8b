// The team joining a search: who helps whom.
#include "team_search.hpp"

#include "briefing.hpp"
#include "test_support.hpp"
#include "uav_agent.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace uavcov {
namespace {

// A searcher that has searched long enough to be helped.
SearchTeamMember searcher(UavId id, Vec2 at, TargetId lost) {
  return {id, at, true, lost, kSearchHelpAfter};
}
SearchTeamMember pursuer(UavId id, Vec2 at, TargetId pursuit) { return {id, at, false, pursuit}; }

TEST(TeamSearch, AHelperWhoseTargetsCanWaitJoins) {
  // GIVEN UAV 1 searching for target 1, and UAV 2 pursuing target 2 seen 20 s ago, with
  //       target 3 in its cell seen 30 s ago; the bound is 60 s
  // THEN UAV 2 helps UAV 1 with target 1.
  const std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), pursuer(2, {80, 80}, 2)};
  const std::vector<SearchTargetView> targets = {
      {1, {15, 12}, 90.0}, {2, {70, 70}, 20.0}, {3, {90, 60}, 30.0}};
  const std::vector<SearchHelp> help = assign_search_help(team, targets, 60.0);
  ASSERT_EQ(help.size(), 1u);
  EXPECT_EQ(help[0], (SearchHelp{2, 1, 1}));
}

TEST(TeamSearch, AUavWhoseTargetWouldPassTheAgeBoundDoesNotHelp) {
  // GIVEN the same, but UAV 2's pursuit target is 61 s old (or a target of its cell is)
  // THEN nobody helps.
  const std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), pursuer(2, {80, 80}, 2)};
  EXPECT_TRUE(assign_search_help(team, {{1, {15, 12}, 90.0}, {2, {70, 70}, 61.0}, {3, {90, 60}, 30.0}},
                                 60.0)
                  .empty());
  EXPECT_TRUE(assign_search_help(team, {{1, {15, 12}, 90.0}, {2, {70, 70}, 20.0}, {3, {90, 60}, 61.0}},
                                 60.0)
                  .empty());
  // A stale target in the searcher's cell is not the helper's to wait for.
  EXPECT_EQ(assign_search_help(team, {{1, {15, 12}, 90.0}, {2, {70, 70}, 20.0}, {3, {12, 30}, 200.0}},
                               60.0)
                .size(),
            1u);
}

TEST(TeamSearch, ASearchGetsHelpOnlyOnceItHasGoneOnAWhile) {
  std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), pursuer(2, {80, 80}, 2)};
  const std::vector<SearchTargetView> targets = {{1, {15, 12}, 90.0}, {2, {70, 70}, 20.0}};
  team[0].searched_for = kSearchHelpAfter - 0.1;
  EXPECT_TRUE(assign_search_help(team, targets, 60.0).empty());
  team[0].searched_for = kSearchHelpAfter;
  EXPECT_EQ(assign_search_help(team, targets, 60.0).size(), 1u);
}

TEST(TeamSearch, ASearchForAStaleTargetGetsHelpAtOnce) {
  // GIVEN UAV 1 searching for target 1 for 1 s, target 1 unseen for 90 s (so 89 s when the
  //       search began), and a bound on staleness of 89 s
  // THEN UAV 2 helps at once; with the bound 1 s later, or the same target unseen only 80 s, it
  //      waits for help_after.
  std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), pursuer(2, {80, 80}, 2)};
  team[0].searched_for = 1.0;
  const std::vector<SearchTargetView> stale = {{1, {15, 12}, 90.0}, {2, {70, 70}, 20.0}};
  const std::vector<SearchTargetView> fresher = {{1, {15, 12}, 80.0}, {2, {70, 70}, 20.0}};
  const std::vector<SearchHelp> help = assign_search_help(team, stale, 1e9, kSearchHelpAfter, 89.0);
  ASSERT_EQ(help.size(), 1u);
  EXPECT_EQ(help[0], (SearchHelp{2, 1, 1}));
  EXPECT_TRUE(assign_search_help(team, stale, 1e9, kSearchHelpAfter, 90.0).empty());
  EXPECT_TRUE(assign_search_help(team, fresher, 1e9, kSearchHelpAfter, 89.0).empty());
}

TEST(TeamSearch, TwoSearchersLeaveNobodyToHelp) {
  const std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), searcher(2, {80, 80}, 2)};
  EXPECT_TRUE(assign_search_help(team, {{1, {15, 12}, 90.0}, {2, {70, 70}, 50.0}}, 1e9).empty());
}

TEST(TeamSearch, TheNearestHelpsAndEachHelpsOneSearchStalestFirst) {
  // GIVEN UAVs 1 and 2 searching (target 1 the staler) and UAVs 3, 4 free, 4 nearer to target 1
  // THEN 4 helps with target 1 and 3 with target 2.
  const std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), searcher(2, {90, 90}, 2),
                                              pursuer(3, {60, 60}, 0), pursuer(4, {30, 30}, 0)};
  const std::vector<SearchTargetView> targets = {{1, {20, 20}, 120.0}, {2, {80, 80}, 40.0}};
  const std::vector<SearchHelp> help = assign_search_help(team, targets, 60.0);
  ASSERT_EQ(help.size(), 2u);
  EXPECT_EQ(help[0], (SearchHelp{4, 1, 1}));
  EXPECT_EQ(help[1], (SearchHelp{3, 2, 2}));
}

TEST(TeamSearch, AHelperKeepsHelpingAndLeavesWhenItsCellGetsOld) {
  // A helper's state is `searching` without a pursuit: it stays a candidate, not a searcher.
  const std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), {2, {20, 30}, true, 0}};
  const std::vector<SearchHelp> help =
      assign_search_help(team, {{1, {15, 12}, 90.0}, {2, {70, 70}, 20.0}}, 60.0);
  ASSERT_EQ(help.size(), 1u);
  EXPECT_EQ(help[0].helper, 2u);
  EXPECT_TRUE(assign_search_help(team, {{1, {15, 12}, 90.0}, {2, {70, 70}, 60.0}}, 60.0).empty());
}

TEST(TeamSearch, EveryUavNamesTheSameHelperWhateverOrderItHeardTheTeamIn) {
  // Each UAV lists itself first and its teammates in arrival order; the answer is one.
  std::vector<SearchTeamMember> team = {searcher(1, {10, 10}, 1), pursuer(2, {50, 50}, 2),
                                        pursuer(3, {50, 50}, 3), pursuer(4, {90, 10}, 4)};
  std::vector<SearchTargetView> targets = {
      {1, {30, 30}, 100.0}, {2, {55, 55}, 10.0}, {3, {45, 45}, 10.0}, {4, {90, 20}, 10.0}};
  const std::vector<SearchHelp> expected = assign_search_help(team, targets, 60.0);
  ASSERT_EQ(expected.size(), 1u);
  EXPECT_EQ(expected[0].helper, 2u);  // 2 and 3 equally near: the smaller id
  std::sort(team.begin(), team.end(),
            [](const SearchTeamMember& a, const SearchTeamMember& b) { return a.id < b.id; });
  do {
    std::reverse(targets.begin(), targets.end());
    EXPECT_EQ(assign_search_help(team, targets, 60.0), expected);
  } while (std::next_permutation(team.begin(), team.end(),
                                 [](const SearchTeamMember& a, const SearchTeamMember& b) {
                                   return a.id < b.id;
                                 }));
}

// Two UAVs in lockstep with unknown paths: target 1 is never seen again, target 2 sits under
// UAV 2, which sees it for the first `shown_for` seconds. Returns, per tick, the two states.
struct TwoUavRun {
  std::vector<UavState> uav1, uav2;
  std::vector<TargetId> helping2;
};
TwoUavRun run_two(SearchMode mode, double help_age, double shown_for, double duration,
                  double speed_error = 0.1) {
  Scenario s = test::paper_scenario(Algorithm::voronoi, duration);
  s.estimation.paths_known = false;
  s.estimation.speed_error = speed_error;
  s.estimation.search = mode;
  s.estimation.help_age = help_age;
  s.uavs = {test::uav_at(1, Vec2(40.0, 50.0)), test::uav_at(2, Vec2(20.0, 80.0))};
  s.targets = {test::stationary_target(1, Vec2(70.0, 50.0)),
               test::stationary_target(2, Vec2(20.0, 80.0))};
  const Mission mission = make_mission(s);
  UavAgent a(mission, 1), b(mission, 2);
  std::vector<UavState> team{a.initial_state(), b.initial_state()};
  TwoUavRun out;
  for (Tick k = 0; k < s.tick_count(); ++k) {
    const double t = s.time_of(k);
    CameraFrame seen_by_2{2, k, t, {}, 0};
    if (t < shown_for) seen_by_2.seen.push_back({2, t, Vec2(20.0, 80.0), Vec2::Zero()});
    const UavState next1 = a.step({1, k, t, {}, 0}, team);
    const UavState next2 = b.step(seen_by_2, team);
    team = {next1, next2};
    out.uav1.push_back(next1);
    out.uav2.push_back(next2);
    out.helping2.push_back(b.helping());
  }
  return out;
}

TEST(TeamSearch, TheTeammateWhoseTargetCanWaitJoinsAndTheSearcherKeepsItsTarget) {
  // WHEN UAV 1 loses target 1 and UAV 2's only target is in view
  const TwoUavRun r = run_two(SearchMode::team, 0.0, 1e9, 120.0);
  std::size_t lost = 0;
  while (lost < r.uav1.size() && r.uav1[lost].mode != UavMode::searching) ++lost;
  ASSERT_LT(lost + 300, r.uav1.size()) << "UAV 1 never searched";
  // THEN after kSearchHelpAfter of search UAV 2 searches for target 1 without taking it, and
  //      UAV 1 keeps it.
  const auto help_from = lost + static_cast<std::size_t>(kSearchHelpAfter / 0.1) + 2;
  for (std::size_t k = lost; k + 2 < help_from; ++k) ASSERT_EQ(r.helping2[k], kNoTarget) << k;
  for (std::size_t k = help_from; k < r.uav1.size(); ++k) {
    ASSERT_EQ(r.uav1[k].mode, UavMode::searching) << k;
    ASSERT_EQ(r.uav1[k].pursuit, 1u) << k;
    ASSERT_EQ(r.uav2[k].mode, UavMode::searching) << k;
    ASSERT_EQ(r.uav2[k].pursuit, kNoTarget) << k;
    ASSERT_EQ(r.helping2[k], 1u) << k;
  }
  // The helper flies its own pattern: it leaves its post under target 2.
  EXPECT_GT((r.uav2.back().position - Vec2(20.0, 80.0)).norm(), 10.0);
}

TEST(TeamSearch, TheLikelySearchIsJoinedAtOnceWhenThePredictionIsStale) {
  // WHEN UAV 1 loses target 1 with `search: likely`, about 30 s after anyone saw it, with
  //      epsilon 0.5 m/s (so the prediction can be off by 15 m, more than R / 2 = 10 m)
  const TwoUavRun r = run_two(SearchMode::likely, 0.0, 1e9, 120.0, 0.5);
  std::size_t lost = 0;
  while (lost < r.uav1.size() && r.uav1[lost].mode != UavMode::searching) ++lost;
  ASSERT_LT(lost + 300, r.uav1.size()) << "UAV 1 never searched";
  // THEN UAV 2 helps from the next tick (it decides from the states of the tick), long before
  //      kSearchHelpAfter, and the searcher keeps its target.
  EXPECT_EQ(r.helping2[lost], kNoTarget);
  for (std::size_t k = lost + 1; k < r.uav1.size(); ++k) {
    ASSERT_EQ(r.helping2[k], 1u) << k;
    ASSERT_EQ(r.uav1[k].pursuit, 1u) << k;
  }
}

TEST(TeamSearch, TheLikelySearchWaitsWhenThePredictionIsFresh) {
  // WHEN the same with epsilon 0.1 m/s (off by at most 3 m, less than R / 2)
  const TwoUavRun r = run_two(SearchMode::likely, 0.0, 1e9, 120.0, 0.1);
  std::size_t lost = 0;
  while (lost < r.uav1.size() && r.uav1[lost].mode != UavMode::searching) ++lost;
  ASSERT_LT(lost + 300, r.uav1.size()) << "UAV 1 never searched";
  // THEN UAV 2 helps only after kSearchHelpAfter of search, as with `team`.
  const auto help_from = lost + static_cast<std::size_t>(kSearchHelpAfter / 0.1) + 2;
  for (std::size_t k = lost; k + 2 < help_from; ++k) ASSERT_EQ(r.helping2[k], kNoTarget) << k;
  for (std::size_t k = help_from; k < r.uav1.size(); ++k) ASSERT_EQ(r.helping2[k], 1u) << k;
}

TEST(TeamSearch, AloneNobodyJoins) {
  const TwoUavRun r = run_two(SearchMode::alone, 0.0, 1e9, 120.0);
  bool searched = false;
  for (std::size_t k = 0; k < r.uav1.size(); ++k) {
    searched = searched || r.uav1[k].mode == UavMode::searching;
    ASSERT_NE(r.uav2[k].mode, UavMode::searching) << k;
    ASSERT_EQ(r.helping2[k], kNoTarget) << k;
  }
  EXPECT_TRUE(searched);
}

TEST(TeamSearch, AHelperLeavesWhenItsOwnTargetReachesTheAgeBound) {
  // GIVEN a bound of 40 s, and target 2 in view of UAV 2 only for the first 50 s (UAV 1 loses
  //       target 1 at about 20 s, so UAV 2 helps from about 40 s)
  const TwoUavRun r = run_two(SearchMode::team, 40.0, 50.0, 150.0);
  // THEN UAV 2 helps while target 2 is younger than 40 s, and not once it is 40 s old.
  bool helped = false;
  for (std::size_t k = 0; k < r.uav2.size(); ++k) {
    const double t = r.uav2[k].time;
    if (r.helping2[k] != kNoTarget) {
      helped = true;
      EXPECT_LT(t, 50.0 + 40.0 + 0.2) << k;
    }
    if (t > 50.0 + 40.0 + 0.2) {
      EXPECT_EQ(r.helping2[k], kNoTarget) << k;
    }
  }
  EXPECT_TRUE(helped);
}

}  // namespace
}  // namespace uavcov
