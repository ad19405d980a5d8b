// Pursuit-target selection: Algorithm 1 (largest gamma), Algorithm 2 (Gamma matrix resolved by
// greedy matching) and Algorithm 3 (Voronoi cells (20)).
#include "pursuit_selection.hpp"

#include "uncertainty.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

namespace uavcov {
namespace {

SelectionProblem problem(UavId self, std::vector<UavView> uavs, std::vector<TargetView> targets) {
  SelectionProblem p;
  p.self = self;
  p.uavs = std::move(uavs);
  p.targets = std::move(targets);
  return p;
}

// The paper's rule of section 4.3, literally: UAV i takes an element of its row that is the
// largest of its column (ties in a column to the smaller UAV id); when its row has several such,
// the largest of them. Returns kNoTarget when its row holds no column maximum.
TargetId paper_rule(const SelectionProblem& p) {
  TargetId pick = kNoTarget;
  double best = -1.0;
  const UavView* self = nullptr;
  for (const UavView& u : p.uavs) {
    if (u.id == p.self) self = &u;
  }
  for (const TargetView& t : p.targets) {
    const double mine = gamma(t.beta, (t.position - self->position).norm());
    bool column_max = true;
    for (const UavView& u : p.uavs) {
      if (u.id == p.self) continue;
      const double theirs = gamma(t.beta, (t.position - u.position).norm());
      if (theirs > mine || (theirs == mine && u.id < p.self)) column_max = false;
    }
    if (column_max && mine > best) {
      best = mine;
      pick = t.id;
    }
  }
  return pick;
}

// ---------------------------------------------------------------------------------------------
// Algorithm 1.

TEST(Algorithm1, LargestGammaWins) {
  // UAV at 0. gamma: target 1 at (10, 0), beta 5 -> 0.5; target 2 at (0, 20), beta 20 -> 1.0;
  // target 3 at (3, 4), beta 2 -> 0.4. The largest is target 2 although target 3 is nearest.
  const SelectionProblem p =
      problem(1, {{1, Vec2::Zero(), kNoTarget}},
              {{1, Vec2(10.0, 0.0), 5.0, true}, {2, Vec2(0.0, 20.0), 20.0, true},
               {3, Vec2(3.0, 4.0), 2.0, true}});
  EXPECT_EQ(select_largest_gamma(p), 2);
}

TEST(Algorithm1, AllGammaZeroPicksTheNearestEligible) {
  // Every beta 0 (all inside the hold time T). Distances 10, 7, 5: target 3 is nearest.
  SelectionProblem p =
      problem(1, {{1, Vec2::Zero(), kNoTarget}},
              {{1, Vec2(10.0, 0.0), 0.0, true}, {2, Vec2(0.0, 7.0), 0.0, true},
               {3, Vec2(3.0, 4.0), 0.0, true}});
  EXPECT_EQ(select_largest_gamma(p), 3);
  // Target 3 in view (ineligible): the nearest eligible is target 2 at 7 m.
  p.targets[2].eligible = false;
  EXPECT_EQ(select_largest_gamma(p), 2);
}

TEST(Algorithm1, TargetInViewIsSkippedEvenWithTheLargestGamma) {
  // Target 2 (gamma 1.0) is in view; the next best is target 1 (0.5).
  const SelectionProblem p =
      problem(1, {{1, Vec2::Zero(), kNoTarget}},
              {{1, Vec2(10.0, 0.0), 5.0, true}, {2, Vec2(0.0, 20.0), 20.0, false},
               {3, Vec2(3.0, 4.0), 2.0, true}});
  EXPECT_EQ(select_largest_gamma(p), 1);
}

TEST(Algorithm1, NothingEligibleGivesNoTarget) {
  const SelectionProblem p = problem(1, {{1, Vec2::Zero(), kNoTarget}},
                                     {{1, Vec2(10.0, 0.0), 5.0, false}});
  EXPECT_EQ(select_largest_gamma(p), kNoTarget);
  EXPECT_EQ(select_largest_gamma(problem(1, {{1, Vec2::Zero(), kNoTarget}}, {})), kNoTarget);
  // The selecting UAV is not in the list.
  EXPECT_EQ(select_largest_gamma(problem(9, {{1, Vec2::Zero(), kNoTarget}},
                                         {{1, Vec2(10.0, 0.0), 5.0, true}})),
            kNoTarget);
}

TEST(Algorithm1, TiesGoToTheSmallerTargetId) {
  // Targets 4 and 2 both 10 m away with beta 5 (gamma 0.5 each); listed 4 first.
  const SelectionProblem p = problem(
      1, {{1, Vec2::Zero(), kNoTarget}},
      {{4, Vec2(10.0, 0.0), 5.0, true}, {2, Vec2(0.0, 10.0), 5.0, true}});
  EXPECT_EQ(select_largest_gamma(p), 2);
  // All zero and equidistant: smaller id too.
  const SelectionProblem z = problem(
      1, {{1, Vec2::Zero(), kNoTarget}},
      {{4, Vec2(10.0, 0.0), 0.0, true}, {2, Vec2(0.0, -10.0), 0.0, true}});
  EXPECT_EQ(select_largest_gamma(z), 2);
}

TEST(Algorithm1, TeammatesAreIgnored) {
  // A teammate right on target 2 and committed to it changes nothing for Algorithm 1.
  const SelectionProblem p = problem(
      1, {{1, Vec2::Zero(), kNoTarget}, {2, Vec2(0.0, 20.0), 2}},
      {{1, Vec2(10.0, 0.0), 5.0, true}, {2, Vec2(0.0, 20.0), 20.0, true}});
  EXPECT_EQ(select_largest_gamma(p), 2);
}

// ---------------------------------------------------------------------------------------------
// Algorithm 2.

TEST(Algorithm2, GreedyResolvesTheCaseWhereThePaperRuleLeavesAUavWithNothing) {
  // GIVEN UAV 1 at (0, 0) and UAV 2 at (0, -10), targets up the y axis:
  //   target 1 (0, 10) beta 10: gamma_1 = 10/10 = 1.0,   gamma_2 = 10/20 = 0.5
  //   target 2 (0, 20) beta 16: gamma_1 = 16/20 = 0.8,   gamma_2 = 16/30 = 0.533
  //   target 3 (0, 30) beta 18: gamma_1 = 18/30 = 0.6,   gamma_2 = 18/40 = 0.45
  // UAV 1 holds every column maximum, so the paper's rule gives UAV 2 nothing.
  // WHEN resolved by greedy matching: 1.0 (UAV 1, target 1) first; then UAV 2's best of the
  //      remaining columns is 0.533 (target 2).
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(0.0, -10.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(0.0, 10.0), 10.0, true},
                                           {2, Vec2(0.0, 20.0), 16.0, true},
                                           {3, Vec2(0.0, 30.0), 18.0, true}};
  ASSERT_EQ(paper_rule(problem(2, uavs, targets)), kNoTarget);  // the crafted situation
  ASSERT_EQ(paper_rule(problem(1, uavs, targets)), 1);
  const TargetId pick1 = select_gamma_matrix(problem(1, uavs, targets));
  const TargetId pick2 = select_gamma_matrix(problem(2, uavs, targets));
  EXPECT_EQ(pick1, 1);
  EXPECT_EQ(pick2, 2);
  EXPECT_NE(pick1, pick2);
}

TEST(Algorithm2, WhereThePaperRuleIsDefinedGreedyAgrees) {
  // UAV 1 at (0, 0), UAV 2 at (100, 0).
  //   target 1 (10, 0)  beta 10: 10/10 = 1.0    | 10/90 = 0.111
  //   target 2 (90, 0)  beta 10: 10/90 = 0.111  | 10/10 = 1.0
  //   target 3 (40, 40) beta 5:  5/56.57 = 0.088 | 5/72.11 = 0.069
  // The paper's rule: UAV 1 has column maxima 1 and 3 and takes the larger, target 1; UAV 2 has
  // target 2. Greedy: the two 1.0 elements tie on gamma and distance; UAV 1 goes first; same.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(100.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(10.0, 0.0), 10.0, true},
                                           {2, Vec2(90.0, 0.0), 10.0, true},
                                           {3, Vec2(40.0, 40.0), 5.0, true}};
  EXPECT_EQ(paper_rule(problem(1, uavs, targets)), 1);
  EXPECT_EQ(paper_rule(problem(2, uavs, targets)), 2);
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 1);
  EXPECT_EQ(select_gamma_matrix(problem(2, uavs, targets)), 2);
}

TEST(Algorithm2, EqualElementsGoToTheSmallerUavId) {
  // Target 5 at (10, 0) is 10 m from UAV 1 at (0, 0) and from UAV 2 at (20, 0), beta 10: both
  // elements are 1.0 at the same distance. Target 6 at (10, 100), beta 1: ~0.00995 for both.
  // UAV 1 (the smaller id) gets target 5, UAV 2 target 6, whatever the order of the list.
  const std::vector<UavView> uavs = {{2, Vec2(20.0, 0.0), kNoTarget},
                                     {1, Vec2(0.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{5, Vec2(10.0, 0.0), 10.0, true},
                                           {6, Vec2(10.0, 100.0), 1.0, true}};
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 5);
  EXPECT_EQ(select_gamma_matrix(problem(2, uavs, targets)), 6);
}

TEST(Algorithm2, CommittedTeammatesAndTheirTargetsAreStruckFirst) {
  // UAV 1 at (0, 0); UAV 2 at (50, 0), committed to target 1.
  //   target 1 (10, 0)   beta 10: gamma_1 = 1.0
  //   target 2 (45, 0)   beta 40: gamma_1 = 40/45 = 0.889, gamma_2 = 40/5 = 8
  //   target 3 (0, -90)  beta 9:  gamma_1 = 0.1
  // Uncommitted, UAV 2 would take target 2 (8 is the largest element) and UAV 1 target 1.
  // Committed, target 1 is struck and so is UAV 2's row: UAV 1 takes target 2.
  std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget}, {2, Vec2(50.0, 0.0), 1}};
  const std::vector<TargetView> targets = {{1, Vec2(10.0, 0.0), 10.0, true},
                                           {2, Vec2(45.0, 0.0), 40.0, true},
                                           {3, Vec2(0.0, -90.0), 9.0, true}};
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 2);
  uavs[1].committed = kNoTarget;
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 1);
  EXPECT_EQ(select_gamma_matrix(problem(2, uavs, targets)), 2);
}

TEST(Algorithm2, OwnCommittedFieldIsIgnored) {
  // The selecting UAV's own `committed` does not strike anything.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), 1}};
  const std::vector<TargetView> targets = {{1, Vec2(10.0, 0.0), 10.0, true},
                                           {2, Vec2(0.0, 90.0), 1.0, true}};
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 1);
}

TEST(Algorithm2, IneligibleTargetsAreNotMatched) {
  // As in the paper-rule-agrees case, but target 1 is in view: UAV 1 falls to target 3
  // (0.088, its only remaining column after UAV 2 takes target 2).
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(100.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(10.0, 0.0), 10.0, false},
                                           {2, Vec2(90.0, 0.0), 10.0, true},
                                           {3, Vec2(40.0, 40.0), 5.0, true}};
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 3);
  EXPECT_EQ(select_gamma_matrix(problem(2, uavs, targets)), 2);
}

// Algorithm 2 as first written: every element of Gamma sorted best first, then the greedy
// matching down the sorted list (the selection now orders only the elements it reaches).
TargetId sorted_greedy(const SelectionProblem& p) {
  struct Element {
    double gamma, distance;
    UavId uav;
    TargetId target;
  };
  std::vector<Element> elements;
  for (const TargetView& t : p.targets) {
    const bool struck = std::any_of(p.uavs.begin(), p.uavs.end(), [&](const UavView& u) {
      return u.id != p.self && u.committed == t.id;
    });
    if (!t.eligible || struck) continue;
    for (const UavView& u : p.uavs) {
      if (u.id != p.self && u.committed != kNoTarget) continue;
      const double d = (t.position - u.position).norm();
      elements.push_back({gamma(t.beta, d), d, u.id, t.id});
    }
  }
  std::sort(elements.begin(), elements.end(), [](const Element& a, const Element& b) {
    return std::tie(b.gamma, a.distance, a.uav, a.target) <
           std::tie(a.gamma, b.distance, b.uav, b.target);
  });
  std::vector<UavId> rows;
  std::vector<TargetId> columns;
  for (const Element& e : elements) {
    if (std::find(rows.begin(), rows.end(), e.uav) != rows.end()) continue;
    if (std::find(columns.begin(), columns.end(), e.target) != columns.end()) continue;
    if (e.uav == p.self) return e.target;
    rows.push_back(e.uav);
    columns.push_back(e.target);
  }
  return kNoTarget;
}

TEST(Algorithm2, ChoosesWhatTheFullySortedMatchingChooses) {
  // Random teams with ties made likely (positions and betas on a coarse grid), some teammates
  // committed, some targets in view: every UAV's choice equals the sorted matching's.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(0, 6);
  std::uniform_int_distribution<int> beta(0, 4);
  std::uniform_int_distribution<int> percent(0, 99);
  int compared = 0;
  for (int round = 0; round < 300; ++round) {
    const int uav_count = 1 + round % 7;
    const int target_count = 1 + (round * 5) % 11;
    std::vector<TargetView> targets;
    for (int j = 1; j <= target_count; ++j) {
      // One round in five lists a target id twice: one column, as the sorted matching has it.
      const TargetId id = round % 5 == 4 && j == target_count && j > 1 ? 1 : j;
      targets.push_back({id, Vec2(10.0 * coordinate(rng), 10.0 * coordinate(rng)),
                         5.0 * beta(rng), percent(rng) >= 15});
    }
    std::vector<UavView> uavs;
    for (int i = 1; i <= uav_count; ++i) {
      const TargetId committed = percent(rng) < 25 ? 1 + percent(rng) % target_count : kNoTarget;
      // And one round in three a UAV id twice: one row.
      const UavId id = round % 3 == 2 && i == uav_count && i > 1 ? 1 : i;
      uavs.push_back({id, Vec2(10.0 * coordinate(rng), 10.0 * coordinate(rng)), committed});
    }
    for (int i = 1; i <= uav_count; ++i) {
      const SelectionProblem p = problem(i, uavs, targets);
      ASSERT_EQ(select_gamma_matrix(p), sorted_greedy(p)) << "round " << round << ", UAV " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 1197);  // the team sizes of the 300 rounds
}

TEST(Algorithm2, MoreUavsThanTargetsLeavesTheLastWithNoTarget) {
  // UAVs 1, 2, 3 at (0, 0), (10, 0), (20, 0); targets 1 (0, 5) and 2 (10, 5), beta 10.
  //   target 1: 10/5 = 2 | 10/11.18 = 0.894 | 10/20.6 = 0.485
  //   target 2: 10/11.18 = 0.894 | 10/5 = 2 | 10/11.18 = 0.894
  // Greedy: the two 2's (UAV 1 first, then UAV 2); UAV 3 is left without a target.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(10.0, 0.0), kNoTarget},
                                     {3, Vec2(20.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(0.0, 5.0), 10.0, true},
                                           {2, Vec2(10.0, 5.0), 10.0, true}};
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 1);
  EXPECT_EQ(select_gamma_matrix(problem(2, uavs, targets)), 2);
  EXPECT_EQ(select_gamma_matrix(problem(3, uavs, targets)), kNoTarget);
}

TEST(Algorithm2, PicksAreUniqueAcrossTheTeam) {
  // Four UAVs, six targets scattered with various betas: every UAV solving the same problem gets
  // a different target.
  const std::vector<UavView> uavs = {{1, Vec2(10.0, 10.0), kNoTarget},
                                     {2, Vec2(90.0, 10.0), kNoTarget},
                                     {3, Vec2(50.0, 50.0), kNoTarget},
                                     {4, Vec2(12.0, 14.0), kNoTarget}};
  const std::vector<TargetView> targets = {
      {1, Vec2(20.0, 20.0), 3.0, true}, {2, Vec2(80.0, 30.0), 12.0, true},
      {3, Vec2(55.0, 45.0), 0.0, true}, {4, Vec2(15.0, 15.0), 1.0, true},
      {5, Vec2(5.0, 90.0), 40.0, true}, {6, Vec2(95.0, 95.0), 25.0, true}};
  std::vector<TargetId> picks;
  for (const UavView& u : uavs) {
    const TargetId t = select_gamma_matrix(problem(u.id, uavs, targets));
    ASSERT_NE(t, kNoTarget);
    picks.push_back(t);
  }
  std::sort(picks.begin(), picks.end());
  EXPECT_EQ(std::adjacent_find(picks.begin(), picks.end()), picks.end());
}

// ---------------------------------------------------------------------------------------------
// Algorithm 3.

TEST(Voronoi, OwnersAreTheNearestUavWithTiesToTheSmallerId) {
  // UAVs listed as [2 at (10, 0), 1 at (0, 0)].
  //   (2, 0): 2 vs 8 -> UAV 1 (index 1)
  //   (8, 1): d^2 65 vs 5 -> UAV 2 (index 0)
  //   (5, 3): d^2 25 + 9 = 34 to both: equality in (20), the smaller id, UAV 1 (index 1).
  const std::vector<UavView> uavs = {{2, Vec2(10.0, 0.0), kNoTarget},
                                     {1, Vec2(0.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(2.0, 0.0), 0.0, true},
                                           {2, Vec2(8.0, 1.0), 0.0, true},
                                           {3, Vec2(5.0, 3.0), 0.0, true}};
  const std::vector<int> owners = voronoi_owners(uavs, targets);
  ASSERT_EQ(owners.size(), 3u);
  EXPECT_EQ(owners[0], 1);
  EXPECT_EQ(owners[1], 0);
  EXPECT_EQ(owners[2], 1);
}

TEST(Voronoi, SelectionAgreesWithTheCellsOfEveryTarget) {
  // The selection tests only its own cell, stopping at the first nearer teammate; it must choose
  // what the cells of voronoi_owners give: the largest gamma among the eligible, uncommitted
  // targets of the own cell, or Algorithm 2 when there is none. Positions on a coarse grid make
  // equal distances (and a shared position) common; one round in four repeats a UAV id.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(0, 5);
  std::uniform_int_distribution<int> percent(0, 99);
  int compared = 0;
  for (int round = 0; round < 300; ++round) {
    const int uav_count = 1 + round % 6;
    const int target_count = 1 + (round * 7) % 13;
    std::vector<TargetView> targets;
    for (int j = 1; j <= target_count; ++j) {
      targets.push_back({j, Vec2(10.0 * coordinate(rng), 10.0 * coordinate(rng)),
                         1.0 + percent(rng) % 5, percent(rng) >= 15});
    }
    std::vector<UavView> uavs;
    for (int i = 1; i <= uav_count; ++i) {
      const TargetId committed = percent(rng) < 20 ? 1 + percent(rng) % target_count : kNoTarget;
      const UavId id = round % 4 == 3 && i == uav_count && i > 1 ? 1 : i;
      uavs.push_back({id, Vec2(10.0 * coordinate(rng), 10.0 * coordinate(rng)), committed});
    }
    for (std::size_t self = 0; self < uavs.size(); ++self) {
      // The selection looks itself up by id: a repeated id is the first of its UAVs.
      if (std::find_if(uavs.begin(), uavs.end(), [&](const UavView& u) {
            return u.id == uavs[self].id;
          }) != uavs.begin() + static_cast<std::ptrdiff_t>(self)) {
        continue;
      }
      const SelectionProblem p = problem(uavs[self].id, uavs, targets);
      const std::vector<int> owners = voronoi_owners(uavs, targets);
      SelectionProblem cell = p;
      cell.targets.clear();
      for (std::size_t j = 0; j < targets.size(); ++j) {
        const bool struck = std::any_of(uavs.begin(), uavs.end(), [&](const UavView& u) {
          return u.id != p.self && u.committed == targets[j].id;
        });
        if (owners[j] == static_cast<int>(self) && targets[j].eligible && !struck) {
          cell.targets.push_back(targets[j]);
        }
      }
      const TargetId expected =
          cell.targets.empty() ? select_gamma_matrix(p) : select_largest_gamma(cell);
      ASSERT_EQ(select_voronoi(p), expected) << "round " << round << ", UAV index " << self;
      ++compared;
    }
  }
  EXPECT_GE(compared, 900);
}

TEST(Voronoi, PursuitTargetComesFromTheOwnCellEvenWhenALargerGammaLiesElsewhere) {
  // UAV 1 at (0, 0), UAV 2 at (100, 0).
  //   target 1 (10, 0) beta 1:   gamma_1 = 0.1                      cell of UAV 1
  //   target 2 (55, 0) beta 100: gamma_1 = 1.818, gamma_2 = 2.222   cell of UAV 2 (45 < 55)
  //   target 3 (95, 0) beta 100: gamma_2 = 20                        cell of UAV 2
  // Algorithm 2 gives UAV 2 target 3 (20), then UAV 1 target 2 (1.818 > 0.1). Algorithm 3 keeps
  // UAV 1 in its cell: target 1.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(100.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(10.0, 0.0), 1.0, true},
                                           {2, Vec2(55.0, 0.0), 100.0, true},
                                           {3, Vec2(95.0, 0.0), 100.0, true}};
  EXPECT_EQ(select_gamma_matrix(problem(1, uavs, targets)), 2);
  EXPECT_EQ(select_voronoi(problem(1, uavs, targets)), 1);
  EXPECT_EQ(select_voronoi(problem(2, uavs, targets)), 3);
}

TEST(Voronoi, EmptyCellFallsBackToTheAlgorithm2Rule) {
  // UAV 1 at (0, 0), UAV 2 at (100, 0); both targets are nearer UAV 2, so UAV 1's cell is empty.
  //   target 1 (90, 0)   beta 9:  gamma_1 = 0.1,   gamma_2 = 0.9
  //   target 2 (100, 20) beta 10: gamma_1 = 10/101.98 = 0.098, gamma_2 = 0.5
  // UAV 1 does not hover: the Algorithm 2 rule gives UAV 2 target 1 (0.9) and UAV 1 target 2.
  // UAV 2 chooses in its own cell: target 1. The picks differ.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(100.0, 0.0), kNoTarget}};
  const std::vector<TargetView> targets = {{1, Vec2(90.0, 0.0), 9.0, true},
                                           {2, Vec2(100.0, 20.0), 10.0, true}};
  const std::vector<int> owners = voronoi_owners(uavs, targets);
  ASSERT_EQ(owners, (std::vector<int>{1, 1}));  // the crafted situation: UAV 1's cell is empty
  EXPECT_EQ(select_voronoi(problem(1, uavs, targets)), 2);
  EXPECT_EQ(select_voronoi(problem(1, uavs, targets)),
            select_gamma_matrix(problem(1, uavs, targets)));
  EXPECT_EQ(select_voronoi(problem(2, uavs, targets)), 1);
}

TEST(Voronoi, CellWithOnlyUnavailableTargetsFallsBackToo) {
  // UAV 1's cell holds target 1 only, and it is in view; target 2 is committed to UAV 2. The
  // fallback (Algorithm 2 over the rest) sends UAV 1 to target 3 in UAV 2's cell.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(100.0, 0.0), 2}};
  const std::vector<TargetView> targets = {{1, Vec2(5.0, 0.0), 10.0, false},
                                           {2, Vec2(95.0, 0.0), 10.0, true},
                                           {3, Vec2(80.0, 10.0), 3.0, true}};
  EXPECT_EQ(select_voronoi(problem(1, uavs, targets)), 3);
  // Without the commitment, UAV 2's cell keeps target 2 for UAV 2 and UAV 1 still gets 3.
  std::vector<UavView> free_uavs = uavs;
  free_uavs[1].committed = kNoTarget;
  EXPECT_EQ(select_voronoi(problem(2, free_uavs, targets)), 2);
  EXPECT_EQ(select_voronoi(problem(1, free_uavs, targets)), 3);
}

TEST(Voronoi, CommittedTeammateTargetInsideTheOwnCellIsSkipped) {
  // Both targets in UAV 1's cell; target 1 (the better) is committed to UAV 2: UAV 1 takes 2.
  const std::vector<UavView> uavs = {{1, Vec2(0.0, 0.0), kNoTarget},
                                     {2, Vec2(100.0, 0.0), 1}};
  const std::vector<TargetView> targets = {{1, Vec2(10.0, 0.0), 10.0, true},
                                           {2, Vec2(0.0, 20.0), 10.0, true}};
  EXPECT_EQ(select_voronoi(problem(1, uavs, targets)), 2);
}

}  // namespace
}  // namespace uavcov
