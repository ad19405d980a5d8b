// The rollout planner: intercept times and its choice on crafted situations (the missions it
// flies are in nodes/test/rollout_mission_test.cpp).
#include "rollout_planner.hpp"

#include "belief.hpp"
#include "briefing.hpp"
#include "pursuit_selection.hpp"
#include "test_support.hpp"
#include "uncertainty.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace uavcov {
namespace {

RolloutLimits paper_limits() {
  RolloutLimits l;
  l.vmax = 1.0;
  l.umax = 0.2;
  l.reach = 18.0;
  l.horizon = 120.0;
  return l;
}

std::function<Vec2(double)> standing(const Vec2& where) {
  return [where](double) { return where; };
}

// Moves in a straight line from `from` at t = 0 with velocity v.
std::function<Vec2(double)> moving(const Vec2& from, const Vec2& v) {
  return [from, v](double t) { return Vec2(from + v * t); };
}

RolloutTarget target(TargetId id, double last_seen, std::function<Vec2(double)> predict) {
  RolloutTarget t;
  t.id = id;
  t.last_seen = last_seen;
  t.predict = std::move(predict);
  return t;
}

TEST(RolloutIntercept, StraightAheadIsTheDistanceLessTheReachAtVmax) {
  const RolloutLimits l = paper_limits();
  const Intercept x = intercept(Vec2(0.0, 0.0), Vec2(1.0, 0.0), standing(Vec2(50.0, 0.0)), 10.0, l);
  EXPECT_NEAR(x.time, 10.0 + (50.0 - l.reach) / l.vmax, 1e-9);
  EXPECT_NEAR((x.point - Vec2(50.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(RolloutIntercept, WithinReachIsNow) {
  const Intercept x =
      intercept(Vec2(0.0, 0.0), Vec2(0.0, 1.0), standing(Vec2(10.0, 0.0)), 3.0, paper_limits());
  EXPECT_DOUBLE_EQ(x.time, 3.0);
}

TEST(RolloutIntercept, TargetBehindIsReachedByBackingUpAsFastAsAhead) {
  // The guidance law flies backwards at Vmax towards a target behind (Remark 1): no U-turn.
  const RolloutLimits l = paper_limits();
  const Vec2 p(50.0, 50.0), h(1.0, 0.0);
  const Intercept ahead = intercept(p, h, standing(Vec2(90.0, 50.0)), 0.0, l);
  const Intercept behind = intercept(p, h, standing(Vec2(10.0, 50.0)), 0.0, l);
  EXPECT_NEAR(behind.time, ahead.time, 1e-9);
}

TEST(RolloutIntercept, ASideTargetCostsTheTurn) {
  // A target square to the side: a quarter turn at Umax first, during which the UAV moves along
  // a circle of radius Vmax / Umax, so it gets there later than one at the same distance ahead.
  const RolloutLimits l = paper_limits();
  const Vec2 p(50.0, 50.0), h(1.0, 0.0);
  const Intercept ahead = intercept(p, h, standing(Vec2(90.0, 50.0)), 0.0, l);
  const Intercept side = intercept(p, h, standing(Vec2(50.0, 90.0)), 0.0, l);
  EXPECT_GT(side.time, ahead.time);
  EXPECT_LT(side.time, ahead.time + (kPi / 2.0) / l.umax);
}

TEST(RolloutIntercept, MovingTowardsComesSoonerMovingAwayLater) {
  // On the line of flight the closing speed is Vmax + v or Vmax - v.
  const RolloutLimits l = paper_limits();
  const Vec2 p(0.0, 0.0), h(1.0, 0.0), q(60.0, 0.0);
  const double v = 0.25;
  const Intercept towards = intercept(p, h, moving(q, Vec2(-v, 0.0)), 0.0, l);
  const Intercept away = intercept(p, h, moving(q, Vec2(v, 0.0)), 0.0, l);
  EXPECT_NEAR(towards.time, (60.0 - l.reach) / (l.vmax + v), 0.05);
  EXPECT_NEAR(away.time, (60.0 - l.reach) / (l.vmax - v), 0.05);
  // The aim point is where the target will be then, not where it is now.
  EXPECT_NEAR(towards.point.x(), 60.0 - v * towards.time, 0.05);
  EXPECT_NEAR(away.point.x(), 60.0 + v * away.time, 0.05);
}

TEST(RolloutSelection, TakesTheTargetThatWouldBeOldestWhenReachedOverTheLargestGamma) {
  // A is near with the larger gamma; B is far the other way and older. Going to A first, B is
  // reached some 55 s later and is then about 205 s old; going to B first, B is about 190 s old
  // and A about 190 s too. Algorithm 3 takes A, the rollout B.
  RolloutProblem p;
  p.self = 1;
  p.time = 200.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(50.0, 50.0), Vec2(1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 100.0, standing(Vec2(50.0, 25.0))),   // A: 100 s old, 25 m
               target(2, 50.0, standing(Vec2(50.0, 110.0)))};  // B: 150 s old, 60 m
  SelectionProblem alg3;
  alg3.self = 1;
  alg3.uavs = {{1, Vec2(50.0, 50.0), kNoTarget}};
  const UncertaintySpec beta_spec;
  alg3.targets = {{1, Vec2(50.0, 25.0), beta(beta_spec, 100.0), true},
                  {2, Vec2(50.0, 110.0), beta(beta_spec, 150.0), true}};
  ASSERT_EQ(select_voronoi(alg3), 1);
  EXPECT_EQ(select_rollout(p), 2);
  EXPECT_LT(rollout_cost(p, 2), rollout_cost(p, 1));
}

TEST(RolloutSelection, IgnoresTargetsInViewAndReturnsNoneWithoutCandidates) {
  RolloutProblem p;
  p.self = 1;
  p.time = 50.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(50.0, 50.0), Vec2(1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 0.0, standing(Vec2(10.0, 10.0))),
               target(2, 50.0, standing(Vec2(55.0, 50.0)))};
  p.targets[0].eligible = false;
  EXPECT_EQ(select_rollout(p), 2);
  p.targets[1].eligible = false;
  EXPECT_EQ(select_rollout(p), kNoTarget);
}

TEST(RolloutSelection, StaysOverItsOwnTargetsInViewInsteadOfLeavingThem) {
  // UAV 1 sits over its two targets (in view); UAV 2's part holds an old target far away.
  // Algorithm 3 would send UAV 1 after it; the rollout planner keeps UAV 1 where it is. Once
  // UAV 1's targets are out of view, it pursues one of them, not UAV 2's.
  RolloutProblem p;
  p.self = 1;
  p.time = 100.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(20.0, 20.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(80.0, 80.0), Vec2(-1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 100.0, standing(Vec2(25.0, 20.0))),
               target(2, 100.0, standing(Vec2(20.0, 28.0))),
               target(3, 0.0, standing(Vec2(85.0, 90.0)))};
  const std::vector<int> owner = balanced_partition(p);
  ASSERT_EQ(owner, (std::vector<int>{0, 0, 1}));
  p.targets[0].eligible = false;
  p.targets[1].eligible = false;
  EXPECT_EQ(select_rollout(p), kNoTarget);
  p.targets[0].eligible = true;
  p.targets[0].last_seen = 60.0;
  EXPECT_EQ(select_rollout(p), 1);
}

TEST(RolloutSelection, NeverTakesATeammatesCommittedTarget) {
  // Target 1 is the best for UAV 1 by far (old, right ahead), but UAV 2 has committed to it.
  RolloutProblem p;
  p.self = 1;
  p.time = 100.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(20.0, 50.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(90.0, 50.0), Vec2(-1.0, 0.0), 1}};
  p.targets = {target(1, 0.0, standing(Vec2(45.0, 50.0))),
               target(2, 80.0, standing(Vec2(20.0, 90.0)))};
  EXPECT_EQ(select_rollout(p), 2);
}

TEST(RolloutSelection, TwoUavsChoosingTogetherSplitTheTargets) {
  // Both UAVs choose in the same tick (nobody committed yet). Each target is near one UAV and
  // far from the other; each UAV, playing the other forward, leaves the far one to its teammate.
  RolloutProblem p;
  p.time = 100.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(20.0, 20.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(80.0, 80.0), Vec2(-1.0, 0.0), kNoTarget}};
  // Target 1 is the older one, so a UAV that ignored its teammate would take it in either case.
  p.targets = {target(1, 0.0, standing(Vec2(85.0, 50.0))),
               target(2, 20.0, standing(Vec2(15.0, 50.0)))};
  p.self = 1;
  const TargetId first = select_rollout(p);
  p.self = 2;
  const TargetId second = select_rollout(p);
  EXPECT_NE(first, kNoTarget);
  EXPECT_NE(second, kNoTarget);
  EXPECT_NE(first, second);
  EXPECT_EQ(first, 2);
  EXPECT_EQ(second, 1);
}

TEST(RolloutCost, CountsATargetFlownOverOnTheWay) {
  // Flying to target 3 along y = 50: target 2, 50 s old, is either on that line (seen in
  // passing, about 22 s in, so its worst age is about 72 s) or 45 m off it (not reached within
  // the 60 s horizon, so it ends 110 s old). Everything else is the same.
  RolloutProblem p;
  p.self = 1;
  p.time = 100.0;
  p.limits = paper_limits();
  p.limits.horizon = 60.0;
  p.uavs = {{1, Vec2(5.0, 50.0), Vec2(1.0, 0.0), kNoTarget}};
  p.targets = {target(2, 50.0, standing(Vec2(45.0, 50.0))),
               target(3, 90.0, standing(Vec2(80.0, 50.0)))};
  const double on_the_way = rollout_cost(p, 3);
  p.targets[0].predict = standing(Vec2(45.0, 95.0));
  const double off_the_way = rollout_cost(p, 3);
  EXPECT_LT(on_the_way, off_the_way);
  EXPECT_GE(on_the_way, 72.0 - 2.0);
  EXPECT_GE(off_the_way, 110.0);
}

TEST(RolloutCost, PlaysTeammatesInsideTheirParts) {
  // Target 1, 100 s old, is 24 m from UAV 2 but in UAV 1's part; UAV 2 owns only target 3,
  // straight ahead of it. Played free, UAV 2 takes target 1 within about 6 s (worst age about
  // 106 s). Played inside
  // its part, as the real UAV 2 chooses, it leaves it, and UAV 1, busy with target 2 first,
  // cannot reach it (some 70 s away) within the 30 s horizon: it ends 130 s old.
  RolloutProblem p;
  p.self = 1;
  p.time = 100.0;
  p.limits = paper_limits();
  p.limits.horizon = 30.0;
  p.uavs = {{1, Vec2(10.0, 10.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(90.0, 90.0), Vec2(0.0, -1.0), kNoTarget}};
  p.targets = {target(1, 0.0, standing(Vec2(66.0, 90.0))),
               target(2, 90.0, standing(Vec2(30.0, 10.0))),
               target(3, 95.0, standing(Vec2(90.0, 60.0)))};
  const double free = rollout_cost(p, 2);
  const double in_parts = rollout_cost(p, 2, {0, 0, 1});
  EXPECT_LT(free, 115.0);
  EXPECT_GE(in_parts, 130.0);
}

TEST(RolloutPartition, GivesAFarCornerToTheIdleUavInsteadOfOneUavTakingAll) {
  // UAV 1 (at x = 10) is the nearest to all three targets, so its Voronoi cell holds them all
  // and UAV 2 (x = 90) would have nothing. Tours: all three cost about 98, the corners A and B
  // together 112, one corner and C 42, a single target 0; UAV 2's way in is 32 m to C, 63 m to
  // a corner, and counts 0.7. The most balanced split leaves C and one corner to UAV 1 (42 plus
  // 0.7 x 12 m, about 50) and gives UAV 2 the other corner (0.7 x 63, about 44), against 64 when
  // UAV 2 takes C and a corner. Standing targets: the look-ahead changes nothing here.
  RolloutProblem p;
  p.self = 1;
  p.time = 0.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(10.0, 50.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(90.0, 50.0), Vec2(-1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 0.0, standing(Vec2(20.0, 10.0))),   // A
               target(2, 0.0, standing(Vec2(20.0, 90.0))),   // B
               target(3, 0.0, standing(Vec2(40.0, 50.0)))};  // C
  std::vector<UavView> views = {{1, Vec2(10.0, 50.0), kNoTarget}, {2, Vec2(90.0, 50.0), kNoTarget}};
  std::vector<TargetView> cells = {{1, Vec2(20.0, 10.0), 1.0, true},
                                   {2, Vec2(20.0, 90.0), 1.0, true},
                                   {3, Vec2(40.0, 50.0), 1.0, true}};
  ASSERT_EQ(voronoi_owners(views, cells), (std::vector<int>{0, 0, 0}));
  const std::vector<int> owner = balanced_partition(p);
  ASSERT_EQ(owner.size(), 3u);
  EXPECT_EQ(owner[2], 0);  // C stays with UAV 1
  EXPECT_EQ(std::count(owner.begin(), owner.end(), 1), 1);  // UAV 2 gets exactly one corner
  EXPECT_NE(owner[0], owner[1]);
}

TEST(RolloutPartition, ATeamDoesNotLeaveARingOfTargetsToOneUavWhileTheOthersWait) {
  // Six targets on a 28 m circle around UAV 1, 28 m apart. UAV 2 (80 m east) and UAV 3 (far
  // north) sit over targets of their own. Counting 0.8 of each footprint, as the two-UAV split
  // does, a 28 m leg would cost only the turn and the ring 30 s, and UAV 1 would keep it all
  // while its teammates wait. A UAV flying a tour of six turns at most of them and sees each
  // target from fewer places; a team of three or more counts 0.3 of the footprint (the ring:
  // 133 s), so UAV 2 takes ring targets too (team4: with 0.8, two UAVs kept corner targets in
  // view while the other two flew tours of seven and nine targets).
  RolloutProblem p;
  p.self = 1;
  p.time = 100.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(50.0, 50.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(130.0, 50.0), Vec2(-1.0, 0.0), kNoTarget},
            {3, Vec2(50.0, 200.0), Vec2(1.0, 0.0), kNoTarget}};
  for (int k = 0; k < 6; ++k) {
    const double a = kPi / 3.0 * k;
    p.targets.push_back(
        target(k + 1, 90.0, standing(Vec2(50.0 + 28.0 * std::cos(a), 50.0 + 28.0 * std::sin(a)))));
  }
  p.targets.push_back(target(7, 100.0, standing(Vec2(130.0, 50.0))));
  p.targets.push_back(target(8, 100.0, standing(Vec2(130.0, 58.0))));
  p.targets.push_back(target(9, 100.0, standing(Vec2(50.0, 200.0))));
  const std::vector<int> owner = balanced_partition(p);
  ASSERT_EQ(owner.size(), 9u);
  EXPECT_EQ(owner[6], 1);  // the teammates keep their own
  EXPECT_EQ(owner[7], 1);
  EXPECT_EQ(owner[8], 2);
  const auto ring_of = [&](int row) { return std::count(owner.begin(), owner.begin() + 6, row); };
  EXPECT_LT(ring_of(0), 6);
  EXPECT_GE(ring_of(1), 1);
}

TEST(RolloutPartition, ATeamCountsTheWholeWayIntoAFarGroup) {
  // Two groups of three targets at opposite corners of a 200 m square, a UAV over each, and
  // UAV 2 in the middle, 110 m from the nearest target of either. A group's tour costs about
  // 57 s; UAV 2 has nothing. It does not fly to a part ahead of time (while the part is in a
  // teammate's view it waits), so a target given to it ages over the whole way in. Counted at
  // half (55 s for target 1), the search handed it target 1 and UAV 1 let that target go
  // (scenarios/clusters.yaml: tau 56 s against Algorithm 3's 41.6 s); counted in full (110 s)
  // each group stays with the UAV over it.
  RolloutProblem p;
  p.self = 1;
  p.time = 0.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(20.0, 20.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(100.0, 100.0), Vec2(1.0, 0.0), kNoTarget},
            {3, Vec2(180.0, 180.0), Vec2(-1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 0.0, standing(Vec2(8.0, 12.0))),
               target(2, 0.0, standing(Vec2(32.0, 12.0))),
               target(3, 0.0, standing(Vec2(20.0, 34.0))),
               target(4, 0.0, standing(Vec2(168.0, 168.0))),
               target(5, 0.0, standing(Vec2(192.0, 168.0))),
               target(6, 0.0, standing(Vec2(180.0, 146.0)))};
  EXPECT_EQ(balanced_partition(p), (std::vector<int>{0, 0, 0, 2, 2, 2}));
}

TEST(RolloutPartition, AnOldTargetGoesToTheUavThatReachesItFirst) {
  // UAV 1 over target 1 with target 2 100 m south (a shuttle of 152 s), UAV 2 over target 3
  // 200 m east; target 4 lies between them, 90 m from UAV 1 and 110 m from UAV 2. Counted as
  // if just seen, target 4 goes to the idle UAV 2 (a shuttle of 172 s against UAV 1's tour of
  // 253 s). Unseen for 300 s it would be 392 s old before UAV 2 got there and 372 s before
  // UAV 1 did: it stays with UAV 1 (scenarios/wide.yaml: two targets near UAV 1's start left
  // in UAV 2's part, first seen at 173 s).
  RolloutProblem p;
  p.self = 1;
  p.time = 400.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(0.0, 0.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(200.0, 0.0), Vec2(-1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 400.0, standing(Vec2(0.0, 0.0))),
               target(2, 400.0, standing(Vec2(0.0, -100.0))),
               target(3, 400.0, standing(Vec2(200.0, 0.0))),
               target(4, 400.0, standing(Vec2(90.0, 0.0)))};
  EXPECT_EQ(balanced_partition(p), (std::vector<int>{0, 0, 1, 1}));
  p.targets[3].last_seen = 100.0;
  EXPECT_EQ(balanced_partition(p), (std::vector<int>{0, 0, 1, 0}));
  // In view it has no age, whenever it was last seen.
  p.targets[3].eligible = false;
  EXPECT_EQ(balanced_partition(p), (std::vector<int>{0, 0, 1, 1}));
}

TEST(RolloutPartition, OnlyATargetOutOfViewForOverAMinuteCountsItsAge) {
  // The same on a smaller scale: target 4 lies 45 m from UAV 1 (a tour of 74 s with it) and
  // 55 m from UAV 2 (a shuttle of 62 s). Out of view for 50 s it would be 87 s old before
  // UAV 2 got there and 77 s before UAV 1 did, but an age that young is what the tours make
  // anyway: it goes to UAV 2. Out of view for 60 s it stays with UAV 1.
  RolloutProblem p;
  p.self = 1;
  p.time = 400.0;
  p.limits = paper_limits();
  p.uavs = {{1, Vec2(0.0, 0.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(100.0, 0.0), Vec2(-1.0, 0.0), kNoTarget}};
  p.targets = {target(1, 400.0, standing(Vec2(0.0, 0.0))),
               target(2, 400.0, standing(Vec2(0.0, -40.0))),
               target(3, 400.0, standing(Vec2(100.0, 0.0))),
               target(4, 350.0, standing(Vec2(45.0, 0.0)))};
  EXPECT_EQ(balanced_partition(p), (std::vector<int>{0, 0, 1, 1}));
  p.targets[3].last_seen = 340.0;
  EXPECT_EQ(balanced_partition(p), (std::vector<int>{0, 0, 1, 0}));
}

TEST(RolloutPartition, SearchesFromSeveralStartsShareWorkNotResults) {
  // GIVEN four UAVs and twenty targets on loops of a 150 m square (team4's size)
  RolloutProblem p;
  p.self = 1;
  p.time = 40.0;
  p.limits = paper_limits();
  for (UavId i = 1; i <= 4; ++i) {
    p.uavs.push_back({i, Vec2(30.0 + 30.0 * i, 20.0 + 25.0 * (i % 3)), Vec2(1.0, 0.0), kNoTarget});
  }
  for (TargetId j = 1; j <= 20; ++j) {
    const Vec2 centre(7.0 * j, 150.0 - 6.5 * j + 30.0 * std::sin(1.3 * j));
    const double radius = 10.0 + j % 5, rate = 0.01 + 0.002 * (j % 4);
    p.targets.push_back(target(j, 0.0, [centre, radius, rate](double t) {
      return Vec2(centre + radius * Vec2(std::cos(rate * t), std::sin(rate * t)));
    }));
  }
  const std::vector<int> all_to_one(20, 0), rotated = [] {
    std::vector<int> r(20);
    for (int j = 0; j < 20; ++j) r[static_cast<std::size_t>(j)] = j % 4;
    return r;
  }();
  // WHEN the searches run together THEN each gives what it gives alone, to the last bit
  const std::vector<ScoredPartition> together =
      search_partitions(p, {{}, all_to_one, rotated}, kPartitionTolerance);
  ASSERT_EQ(together.size(), 3u);
  const std::vector<std::vector<int>> starts = {{}, all_to_one, rotated};
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const ScoredPartition alone = search_partition(p, starts[k], kPartitionTolerance);
    EXPECT_EQ(together[k].owner, alone.owner) << "start " << k;
    EXPECT_EQ(together[k].costs, alone.costs) << "start " << k;
  }
  EXPECT_EQ(together[0].owner, balanced_partition(p));
}

TEST(RolloutCost, ASpeedBoundOnlySavesWorkNeverChangesTheCost) {
  // GIVEN a team of four and twelve targets crossing a 150 m square, some of them flown over
  // WHEN every target carries the bound of its speed (which lets the played-out future skip the
  //      checks of targets far from a flight), and again without it
  // THEN every candidate's cost, and the choice, are the same to the last bit.
  RolloutProblem p;
  p.self = 2;
  p.time = 40.0;
  p.limits = paper_limits();
  p.limits.horizon = 75.0;
  p.uavs = {{1, Vec2(10.0, 10.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(140.0, 20.0), Vec2(0.0, 1.0), kNoTarget},
            {3, Vec2(75.0, 75.0), Vec2(-1.0, 0.0), 4},
            {4, Vec2(20.0, 130.0), Vec2(0.0, -1.0), kNoTarget}};
  for (int k = 0; k < 12; ++k) {
    const Vec2 from(12.0 * k + 5.0, 150.0 - 11.0 * k);
    const Vec2 v(0.25 * std::cos(0.7 * k), 0.25 * std::sin(0.7 * k));
    RolloutTarget t = target(k + 1, 3.0 * k, moving(from, v));
    t.max_speed = v.norm();
    p.targets.push_back(t);
  }
  RolloutProblem unbounded = p;
  for (RolloutTarget& t : unbounded.targets) t.max_speed = std::numeric_limits<double>::infinity();
  const std::vector<int> partition = balanced_partition(p);
  for (const RolloutTarget& t : p.targets) {
    EXPECT_EQ(rollout_cost(p, t.id, partition), rollout_cost(unbounded, t.id, partition)) << t.id;
  }
  EXPECT_EQ(select_rollout(p), select_rollout(unbounded));
}

TEST(RolloutSelection, CandidatesCutShortByTheirBoundNeverChangeTheChoice) {
  // GIVEN teams of four and twenty targets on straight lines, targets last seen over a minute
  // WHEN a UAV chooses (select_rollout stops playing a candidate once its worst age is sure to
  //      exceed the best cost so far)
  // THEN it picks the candidate of the smallest full rollout_cost, ties to the smaller id.
  for (int layout = 0; layout < 6; ++layout) {
    RolloutProblem p;
    p.self = 1 + layout % 4;
    p.time = 100.0;
    p.limits = paper_limits();
    p.limits.horizon = 75.0;
    for (int i = 0; i < 4; ++i) {
      const double a = 1.3 * i + 0.4 * layout;
      p.uavs.push_back({i + 1, Vec2(75.0 + 50.0 * std::cos(a), 75.0 + 50.0 * std::sin(a)),
                        Vec2(std::cos(2.0 * a), std::sin(2.0 * a)), kNoTarget});
    }
    for (int k = 0; k < 20; ++k) {
      const double a = 2.4 * k + layout;
      const Vec2 from(75.0 + (10.0 + 3.0 * k) * std::cos(a), 75.0 + (10.0 + 3.0 * k) * std::sin(a));
      const Vec2 v(0.2 * std::cos(0.7 * k + layout), 0.2 * std::sin(0.7 * k + layout));
      RolloutTarget t = target(k + 1, 5.0 * ((k * 7 + layout) % 20), moving(from, v));
      t.max_speed = v.norm();
      p.targets.push_back(t);
    }
    const std::vector<int> partition = balanced_partition(p);
    const int self_row = p.self - 1;
    const bool has_own = std::count(partition.begin(), partition.end(), self_row) > 0;
    TargetId best = kNoTarget;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < p.targets.size(); ++j) {
      if (has_own && partition[j] != self_row) continue;
      const double cost = rollout_cost(p, p.targets[j].id, partition);
      if (cost < least) {
        least = cost;
        best = p.targets[j].id;
      }
    }
    ASSERT_NE(best, kNoTarget);
    EXPECT_EQ(select_rollout(p, partition), best) << "layout " << layout;
  }
}

TEST(RolloutPartition, ItsBoundsRuleOutOnlyMovesThatCannotBeTaken) {
  // GIVEN teams of two to five UAVs and 6-26 targets, clustered (parts of two or three targets
  //       and of eight or more), moving, some out of view for over a minute, from the Voronoi
  //       cells and from a split dealt round the team
  // WHEN the partition is searched with the lower bounds that rule moves out before their tours
  //      are computed, and again computing every move's tours
  // THEN both searches give the same split and the same costs, to the last bit.
  std::size_t smallest = 100, largest = 0;
  for (int layout = 0; layout < 40; ++layout) {
    RolloutProblem p;
    p.self = 1;
    p.time = 100.0;
    p.limits = paper_limits();
    const int uavs = 2 + layout % 4, targets = 6 + (layout * 7) % 21;
    for (int i = 0; i < uavs; ++i) {
      const double a = 2.1 * i + 0.7 * layout;
      p.uavs.push_back({i + 1, Vec2(75.0 + 60.0 * std::cos(a), 75.0 + 60.0 * std::sin(a)),
                        Vec2(std::cos(a), std::sin(a)), kNoTarget});
    }
    for (int k = 0; k < targets; ++k) {
      // Up to four clusters of several sizes, about 25 m across.
      const int cluster = (k * k + layout) % (1 + layout % 4);
      const Vec2 centre(30.0 + 90.0 * std::abs(std::sin(1.7 * cluster + 0.3 * layout)),
                        30.0 + 90.0 * std::abs(std::cos(2.3 * cluster + 0.5 * layout)));
      const Vec2 from = centre + Vec2(12.0 * std::sin(3.1 * k + layout), 12.0 * std::cos(1.9 * k));
      const Vec2 v(0.25 * std::cos(0.9 * k + layout), 0.25 * std::sin(0.9 * k + layout));
      p.targets.push_back(target(k + 1, 10.0 * ((k * 3 + layout) % 10), moving(from, v)));
    }
    std::vector<int> dealt(p.targets.size());
    for (std::size_t j = 0; j < dealt.size(); ++j) dealt[j] = static_cast<int>((j * 5 + 1) % p.uavs.size());
    for (const std::vector<int>& start : {std::vector<int>{}, dealt}) {
      const ScoredPartition bounded = search_partition(p, start, kPartitionTolerance);
      const ScoredPartition every = search_partition(p, start, kPartitionTolerance, false);
      EXPECT_EQ(bounded.owner, every.owner) << "layout " << layout;
      EXPECT_EQ(bounded.costs, every.costs) << "layout " << layout;
      for (int i = 0; i < uavs; ++i) {
        const auto part = static_cast<std::size_t>(std::count(every.owner.begin(), every.owner.end(), i));
        if (part > 0) smallest = std::min(smallest, part);
        largest = std::max(largest, part);
      }
    }
  }
  // The layouts reach the bounds' special cases: parts of two (a three-target tour) and parts
  // too large for the exact tour.
  EXPECT_LE(smallest, 2u);
  EXPECT_GE(largest, 9u);
}

TEST(RolloutAim, IsTheInterceptPointOfThePredictedPath) {
  // GIVEN targets moving on loops, seen moving, and UAVs at several places and headings
  // WHEN a pursuing UAV aims (rollout_aim, which does not plan the leg to the point it returns)
  // THEN it aims at intercept()'s point, to the last bit.
  Scenario s = test::paper_scenario(Algorithm::rollout, 300.0);
  s.uavs = {test::uav_at(1, Vec2(10.0, 10.0))};
  for (int k = 0; k < 4; ++k) {
    TargetSpec t;
    t.id = k + 1;
    t.path.kind = PathKind::loop;
    t.path.points = {Vec2(20.0 + 15.0 * k, 20.0), Vec2(90.0, 30.0 + 12.0 * k),
                     Vec2(40.0, 85.0 - 5.0 * k)};
    t.speed = 0.15 + 0.05 * k;
    t.phase = 0.2 * k;
    t.speed_variation = 0.0;
    s.targets.push_back(t);
  }
  const Belief belief(make_mission(s));
  const RolloutLimits limits = rollout_limits(s, 1.0, 0.2);
  for (std::size_t j = 0; j < belief.size(); ++j) {
    for (int place = 0; place < 6; ++place) {
      UavState own;
      own.position = Vec2(5.0 + 17.0 * place, 95.0 - 13.0 * place);
      own.heading = Vec2(std::cos(1.1 * place), std::sin(1.1 * place));
      const double time = 7.0 * place;
      const Intercept expected =
          intercept(own.position, own.heading,
                    [&belief, j](double t) { return belief.predict_at(j, t); }, time, limits);
      const Vec2 aim = rollout_aim(s, belief, j, own, time, 1.0, 0.2);
      EXPECT_EQ(aim.x(), expected.point.x()) << j << " " << place;
      EXPECT_EQ(aim.y(), expected.point.y()) << j << " " << place;
    }
  }
}

}  // namespace
}  // namespace uavcov
