// A UAV's belief: merging measurements and snapshots, and the believed visit record.
#include "belief.hpp"

#include "briefing.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace uavcov {
namespace {

using test::stationary_target;

// Three targets given out of id order; target 2 moves along a square loop at 0.5 m/s.
Scenario three_targets() {
  Scenario s = test::paper_scenario(Algorithm::voronoi);
  s.uavs = {test::uav_at(1, Vec2(0.0, 0.0)), test::uav_at(2, Vec2(50.0, 50.0))};
  TargetSpec moving;
  moving.id = 2;
  moving.path.kind = PathKind::loop;
  moving.path.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0), Vec2(0.0, 10.0)};
  moving.speed = 0.5;
  moving.phase = 0.0;
  moving.speed_variation = 0.0;
  s.targets = {stationary_target(3, Vec2(80.0, 80.0)), moving,
               stationary_target(1, Vec2(20.0, 30.0))};
  return s;
}

Observation obs(TargetId id, double time, const Vec2& where, const Vec2& velocity = Vec2::Zero()) {
  return {id, time, where, velocity};
}

TEST(Belief, FindsTargetsWhoseIdsAreNotTheirPlaces) {
  // Ids 2, 5 and 9: the lookup that tries id - 1 as the place must fall back to the search, and
  // an id whose place would hold another target is not found there.
  Scenario s = three_targets();
  s.targets = {stationary_target(9, Vec2(80.0, 80.0)), stationary_target(5, Vec2(10.0, 10.0)),
               stationary_target(2, Vec2(20.0, 30.0))};
  Belief b(make_mission(s));
  EXPECT_EQ(b.index_of(2), 0);
  EXPECT_EQ(b.index_of(5), 1);
  EXPECT_EQ(b.index_of(9), 2);
  for (const TargetId absent : {0, 1, 3, 4, 10, -1}) EXPECT_EQ(b.index_of(absent), -1) << absent;
  EXPECT_TRUE(b.merge(obs(9, 1.0, Vec2(81.0, 80.0)), 1));
  EXPECT_FALSE(b.merge(obs(3, 1.0, Vec2(0.0, 0.0)), 1));
  EXPECT_EQ(b.last_seen_at(2), 1.0);
  EXPECT_EQ(b.last_seen_at(1), 0.0);
}

TEST(Belief, StartsFromTheBriefingSortedById) {
  const Belief b(make_mission(three_targets()));
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b.index_of(1), 0);
  EXPECT_EQ(b.index_of(2), 1);
  EXPECT_EQ(b.index_of(3), 2);
  EXPECT_EQ(b.index_of(7), -1);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.last_seen_at(i), 0.0);
    EXPECT_EQ(b.entry_at(i).observer, 0);
  }
  // The briefing of target 1 is its true start (20, 30); target 2 is predicted along its known
  // loop from (0, 0) at 0.5 m/s: at t = 30, s = 15, i.e. (10, 5).
  EXPECT_EQ(b.entry_at(0).measurement.position, Vec2(20.0, 30.0));
  const Vec2 p = b.predict_at(1, 30.0);
  EXPECT_NEAR(p.x(), 10.0, 1e-12);
  EXPECT_NEAR(p.y(), 5.0, 1e-12);
}

TEST(Belief, NewerMeasurementWinsOlderIsIgnored) {
  Belief b(make_mission(three_targets()));
  EXPECT_TRUE(b.merge(obs(1, 1.0, Vec2(21.0, 30.0)), 2));
  EXPECT_EQ(b.last_seen_at(0), 1.0);
  EXPECT_EQ(b.entry_at(0).observer, 2);
  // Older: ignored whoever sent it.
  EXPECT_FALSE(b.merge(obs(1, 0.5, Vec2(99.0, 99.0)), 1));
  EXPECT_EQ(b.last_seen_at(0), 1.0);
  EXPECT_EQ(b.entry_at(0).measurement.position, Vec2(21.0, 30.0));
  EXPECT_EQ(b.entry_at(0).observer, 2);
  // Newer again: taken.
  EXPECT_TRUE(b.merge(obs(1, 1.1, Vec2(22.0, 30.0)), 2));
  EXPECT_EQ(b.entry_at(0).measurement.position, Vec2(22.0, 30.0));
}

TEST(Belief, EqualTimeGoesToTheSmallerObserverWhateverTheArrivalOrder) {
  const Mission mission = make_mission(three_targets());
  const Observation from_1 = obs(1, 2.0, Vec2(20.5, 30.0));
  const Observation from_3 = obs(1, 2.0, Vec2(19.5, 30.0));

  Belief small_first(mission);
  EXPECT_TRUE(small_first.merge(from_1, 1));
  EXPECT_FALSE(small_first.merge(from_3, 3));

  Belief large_first(mission);
  EXPECT_TRUE(large_first.merge(from_3, 3));
  EXPECT_TRUE(large_first.merge(from_1, 1));

  for (const Belief* b : {&small_first, &large_first}) {
    EXPECT_EQ(b->entry_at(0).observer, 1);
    EXPECT_EQ(b->entry_at(0).measurement.position, Vec2(20.5, 30.0));
    EXPECT_EQ(b->last_seen_at(0), 2.0);
  }
  // The same measurement again changes nothing.
  EXPECT_FALSE(small_first.merge(from_1, 1));
}

TEST(Belief, ARealMeasurementBeatsTheBriefingAtTimeZero) {
  Belief b(make_mission(three_targets()));
  // Briefing of target 3: (80, 80), observer 0. A camera sees it at (80.4, 79.7) at t = 0.
  EXPECT_TRUE(b.merge(obs(3, 0.0, Vec2(80.4, 79.7)), 5));
  EXPECT_EQ(b.entry_at(2).observer, 5);
  EXPECT_EQ(b.entry_at(2).measurement.position, Vec2(80.4, 79.7));
  EXPECT_EQ(b.last_seen_at(2), 0.0);
  // A briefing-like message (observer 0) at the same instant does not take it back.
  EXPECT_FALSE(b.merge(obs(3, 0.0, Vec2(80.0, 80.0)), 0));
  EXPECT_EQ(b.entry_at(2).observer, 5);
}

TEST(Belief, UnknownTargetIsIgnored) {
  Belief b(make_mission(three_targets()));
  EXPECT_FALSE(b.merge(obs(42, 5.0, Vec2(1.0, 1.0)), 1));
  EXPECT_EQ(b.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(b.last_seen_at(i), 0.0);
}

TEST(Belief, MergedMeasurementDrivesThePrediction) {
  Belief b(make_mission(three_targets()));
  // Target 2 seen at t = 4 at (10, 2) moving up the second side at 0.4 m/s (s = 12): at t = 9,
  // s = 12 + 2 = 14, (10, 4), not the briefing's s = 4.5 = (4.5, 0).
  ASSERT_TRUE(b.merge(obs(2, 4.0, Vec2(10.0, 2.0), Vec2(0.0, 0.4)), 1));
  const Vec2 p = b.predict_at(1, 9.0);
  EXPECT_NEAR(p.x(), 10.0, 1e-12);
  EXPECT_NEAR(p.y(), 4.0, 1e-12);
}

TEST(Belief, CopyIsDeep) {
  Belief a(make_mission(three_targets()));
  Belief b = a;
  ASSERT_TRUE(a.merge(obs(2, 4.0, Vec2(10.0, 2.0), Vec2(0.0, 0.4)), 1));
  EXPECT_EQ(b.last_seen_at(1), 0.0);
  EXPECT_NEAR(b.predict_at(1, 9.0).x(), 4.5, 1e-12);  // still the briefing's prediction
}

TEST(Belief, SnapshotMergeRespectsUpToTime) {
  const Mission mission = make_mission(three_targets());
  // The teammate (UAV 2) has: target 1 seen at 1.0 by 2, target 2 seen at 2.0 by 3, target 3
  // only briefed.
  Belief teammate(mission);
  ASSERT_TRUE(teammate.merge(obs(1, 1.0, Vec2(20.0, 31.0)), 2));
  ASSERT_TRUE(teammate.merge(obs(2, 2.0, Vec2(1.0, 0.0), Vec2(0.5, 0.0)), 3));
  const BeliefSnapshot snap = teammate.snapshot(2, 2.0);
  EXPECT_EQ(snap.uav, 2);
  EXPECT_EQ(snap.time, 2.0);
  ASSERT_EQ(snap.targets.size(), 3u);

  Belief mine(mission);
  // Up to 1.5: only the 1.0 entry.
  EXPECT_EQ(mine.merge(snap, 1.5), 1);
  EXPECT_EQ(mine.last_seen_at(0), 1.0);
  EXPECT_EQ(mine.entry_at(0).observer, 2);
  EXPECT_EQ(mine.last_seen_at(1), 0.0);
  // Up to 2.0 (inclusive): the 2.0 entry too, keeping its original observer 3.
  EXPECT_EQ(mine.merge(snap, 2.0), 1);
  EXPECT_EQ(mine.last_seen_at(1), 2.0);
  EXPECT_EQ(mine.entry_at(1).observer, 3);
  // Nothing new the third time; the briefing entry of target 3 is never "merged".
  EXPECT_EQ(mine.merge(snap, 10.0), 0);
  EXPECT_EQ(mine.entry_at(2).observer, 0);
}

TEST(Belief, SnapshotDoesNotOverrideFresherOwnKnowledge) {
  const Mission mission = make_mission(three_targets());
  Belief teammate(mission);
  ASSERT_TRUE(teammate.merge(obs(1, 1.0, Vec2(20.0, 31.0)), 2));
  Belief mine(mission);
  ASSERT_TRUE(mine.merge(obs(1, 3.0, Vec2(20.0, 32.0)), 1));
  EXPECT_EQ(mine.merge(teammate.snapshot(2, 3.0), 5.0), 0);
  EXPECT_EQ(mine.last_seen_at(0), 3.0);
  EXPECT_EQ(mine.entry_at(0).observer, 1);
}

TEST(Belief, BelievedVisitRecordCountsVisits) {
  // dt = 0.1, so a new visit starts when a measurement comes more than 0.15 s after the last.
  Belief b(make_mission(three_targets()));
  const Vec2 at(20.0, 30.0);
  // Visit 1: 0.1, 0.2, 0.3 (0.1 after the briefing at 0). Visit 2: 5.0, 5.1 (gap 4.7).
  // Visit 3: 12.0 (gap 6.9). Largest gap 6.9.
  for (double t : {0.1, 0.2, 0.3, 5.0, 5.1, 12.0}) ASSERT_TRUE(b.merge(obs(1, t, at), 1));
  EXPECT_EQ(b.believed_at(0).visits, 3);
  EXPECT_NEAR(b.believed_at(0).max_gap, 6.9, 1e-12);
  // Measurements of the same instant from another UAV do not make another visit.
  ASSERT_FALSE(b.merge(obs(1, 12.0, at), 2));
  EXPECT_EQ(b.believed_at(0).visits, 3);
  // A target never measured has no believed visit.
  EXPECT_EQ(b.believed_at(2).visits, 0);
}

TEST(Belief, BelievedVisitRecordCountsAVisitAtTimeZero) {
  // A target under a UAV at t = 0 (the real measurement replaces the briefing), then out of view,
  // then seen again at 5.0: that is two visits, as the ground truth counts them (a visit starting
  // at tick 0, another at 5.0).
  Belief b(make_mission(three_targets()));
  const Vec2 at(20.0, 30.0);
  ASSERT_TRUE(b.merge(obs(1, 0.0, at), 1));
  EXPECT_EQ(b.believed_at(0).visits, 1);
  ASSERT_TRUE(b.merge(obs(1, 5.0, at), 1));
  EXPECT_EQ(b.believed_at(0).visits, 2);
  EXPECT_NEAR(b.believed_at(0).max_gap, 5.0, 1e-12);
}

}  // namespace
}  // namespace uavcov

// ---- unknown paths: the Kalman filter behind the belief (issue 9) ---------------------------

namespace uavcov {
namespace {

TEST(BeliefUnknownPaths, TeammatesThatHeardTheSameMeasurementsHoldTheSameEstimate) {
  // GIVEN two UAVs' beliefs with unknown paths
  // WHEN UAV 1 hears its own measurements at once and UAV 2's a tick later, while UAV 2 hears
  //      them the other way round, plus a snapshot repeating what already arrived
  // THEN both predict the same position with the same covariance, bit for bit.
  Scenario s = three_targets();
  s.estimation.paths_known = false;
  s.estimation.position_error = 0.4;
  const Mission mission = make_mission(s);
  Belief a(mission);
  Belief b(mission);
  std::vector<Observation> by1, by2;
  for (int k = 1; k <= 40; ++k) {
    const double t = 0.1 * k;
    by1.push_back(obs(1, t, Vec2(20.0 + 0.2 * t, 30.0 + 0.01 * (k % 3)), Vec2(0.2, 0.0)));
    by2.push_back(obs(1, t, Vec2(20.0 + 0.2 * t + 0.05, 30.0 - 0.02), Vec2(0.21, -0.01)));
  }
  for (std::size_t k = 0; k < by1.size(); ++k) {
    a.merge(by1[k], 1);
    if (k > 0) a.merge(by2[k - 1], 2);
    b.merge(by2[k], 2);
    if (k > 0) b.merge(by1[k - 1], 1);
  }
  a.merge(by2.back(), 2);
  b.merge(by1.back(), 1);
  b.merge(a.snapshot(1, 4.0), 4.0);  // duplicates only
  const std::size_t j = static_cast<std::size_t>(a.index_of(1));
  for (double t : {4.0, 10.0, 60.0}) {
    EXPECT_EQ(a.predict_at(j, t), b.predict_at(j, t)) << t;
    EXPECT_EQ(a.covariance_at(j, t), b.covariance_at(j, t)) << t;
  }
  // The estimate moved with the measurements, and its uncertainty grows out of view.
  EXPECT_NEAR(a.predict_at(j, 4.0).x(), 20.8, 0.1);
  EXPECT_GT(a.covariance_at(j, 60.0)(0, 0), a.covariance_at(j, 4.0)(0, 0));
}

TEST(BeliefUnknownPaths, KnownPathsCarryNoCovariance) {
  const Mission mission = make_mission(three_targets());
  const Belief a(mission);
  EXPECT_EQ(a.covariance_at(0, 10.0), Mat2::Zero());
}

}  // namespace
}  // namespace uavcov
