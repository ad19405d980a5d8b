// The collision rule of section 4.3: within d_safe the larger id yields to the smaller.
#include "collision_avoidance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace uavcov {
namespace {

constexpr double kSafe = 5.0;

TEST(CollisionRule, LargerIdYieldsInsideDsafe) {
  // UAV 2 at (0, 0), UAV 1 at (3, 0): 3 m < 5 m, so 2 yields to 1, away along -x.
  const YieldDecision d =
      collision_rule(2, Vec2::Zero(), {{1, Vec2(3.0, 0.0), kNoTarget}}, kSafe);
  EXPECT_TRUE(d.yield);
  EXPECT_EQ(d.to, 1);
  EXPECT_NEAR(d.away.x(), -1.0, 1e-15);
  EXPECT_NEAR(d.away.y(), 0.0, 1e-15);
}

TEST(CollisionRule, NoYieldAtOrBeyondDsafe) {
  // (3, 4) is exactly 5 m away: "at least d_safe apart" means the larger id carries on.
  EXPECT_FALSE(collision_rule(2, Vec2::Zero(), {{1, Vec2(3.0, 4.0), kNoTarget}}, kSafe).yield);
  EXPECT_FALSE(collision_rule(2, Vec2::Zero(), {{1, Vec2(5.0001, 0.0), kNoTarget}}, kSafe).yield);
  // Just inside yields.
  EXPECT_TRUE(collision_rule(2, Vec2::Zero(), {{1, Vec2(4.9999, 0.0), kNoTarget}}, kSafe).yield);
}

TEST(CollisionRule, SmallerIdNeverYields) {
  // UAV 1 with UAV 2 at 1 m, and with UAV 3 on the same spot: UAV 1 carries on.
  const YieldDecision d = collision_rule(
      1, Vec2::Zero(), {{2, Vec2(1.0, 0.0), kNoTarget}, {3, Vec2::Zero(), kNoTarget}}, kSafe);
  EXPECT_FALSE(d.yield);
  EXPECT_EQ(d.away, Vec2::Zero());
}

TEST(CollisionRule, ItselfInTheTeamIsSkipped) {
  EXPECT_FALSE(collision_rule(2, Vec2::Zero(), {{2, Vec2::Zero(), kNoTarget}}, kSafe).yield);
}

TEST(CollisionRule, AwayFromSeveralSmallerIdsWeightedByNearness) {
  // UAV 3 at 0; UAV 1 at (2, 0) (2 m), UAV 2 at (0, 4) (4 m), UAV 4 at (1, 0) (larger id:
  // ignored). It yields to the nearest smaller id, UAV 1. Away = sum of offset / d^2 =
  // (-2, 0)/4 + (0, -4)/16 = (-0.5, -0.25), normalised (-0.894427, -0.447214).
  const YieldDecision d = collision_rule(3, Vec2::Zero(),
                                         {{1, Vec2(2.0, 0.0), kNoTarget},
                                          {2, Vec2(0.0, 4.0), kNoTarget},
                                          {4, Vec2(1.0, 0.0), kNoTarget}},
                                         kSafe);
  EXPECT_TRUE(d.yield);
  EXPECT_EQ(d.to, 1);
  EXPECT_NEAR(d.away.x(), -2.0 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(d.away.y(), -1.0 / std::sqrt(5.0), 1e-12);
}

TEST(CollisionRule, OnlyTeammatesInsideDsafeCount) {
  // UAV 1 far (20 m), UAV 2 close (1 m): yields to 2, away from 2 only.
  const YieldDecision d = collision_rule(
      3, Vec2(10.0, 10.0), {{1, Vec2(30.0, 10.0), kNoTarget}, {2, Vec2(10.0, 11.0), kNoTarget}},
      kSafe);
  EXPECT_TRUE(d.yield);
  EXPECT_EQ(d.to, 2);
  EXPECT_NEAR(d.away.x(), 0.0, 1e-15);
  EXPECT_NEAR(d.away.y(), -1.0, 1e-15);
}

TEST(CollisionRule, CoincidentPositionsSeparateAlongPlusX) {
  const YieldDecision d =
      collision_rule(2, Vec2(7.0, 7.0), {{1, Vec2(7.0, 7.0), kNoTarget}}, kSafe);
  EXPECT_TRUE(d.yield);
  EXPECT_EQ(d.to, 1);
  EXPECT_EQ(d.away, Vec2(1.0, 0.0));
  EXPECT_TRUE(std::isfinite(d.away.x()) && std::isfinite(d.away.y()));
}

TEST(KeepApart, ActsTwoStepsAtVmaxAndAQuarterBeyondDsafe) {
  // d_safe 5 m, Vmax 1 m/s, dt 0.1 s: a pair closes in by at most 0.2 m a tick; 5 + 0.225.
  EXPECT_DOUBLE_EQ(keep_apart_trigger(5.0, 1.0, 0.1), 5.225);
  EXPECT_DOUBLE_EQ(keep_apart_trigger(5.0, 2.0, 0.1), 5.45);
}

TEST(KeepApart, TheLargerIdYieldsEarlyEnoughToTurnAway) {
  // Beyond the trigger, (pi/2 - 1) Vmax / Umax: 5.225 + 0.5708 / 0.2 = 8.0790 m.
  EXPECT_NEAR(keep_apart_yield_distance(5.0, 1.0, 0.2, 0.1), 5.225 + (0.5 * kPi - 1.0) / 0.2, 1e-12);
  EXPECT_NEAR(keep_apart_yield_distance(5.0, 1.0, 0.2, 0.1), 8.0790, 1e-4);
}

TEST(KeepApart, AStepClosesInWhenItHasAComponentTowardsANearTeammate) {
  // GIVEN the UAV at the origin and UAV 1 at (5, 0), within 5.225
  const std::vector<UavView> near{{1, Vec2(5.0, 0.0), kNoTarget}};
  // THEN a step towards it, or obliquely towards it, closes in; away from it, or square to the
  //      line (no component towards it), does not.
  EXPECT_TRUE(closes_in(2, Vec2::Zero(), Vec2(0.1, 0.0), near, 5.225));
  EXPECT_TRUE(closes_in(2, Vec2::Zero(), Vec2(0.01, 0.1), near, 5.225));
  EXPECT_FALSE(closes_in(2, Vec2::Zero(), Vec2(-0.1, 0.0), near, 5.225));
  EXPECT_FALSE(closes_in(2, Vec2::Zero(), Vec2(0.0, 0.1), near, 5.225));
  EXPECT_FALSE(closes_in(2, Vec2::Zero(), Vec2::Zero(), near, 5.225));
  // Whatever the ids: the smaller id is held back too.
  EXPECT_TRUE(closes_in(0, Vec2::Zero(), Vec2(0.1, 0.0), near, 5.225));
  // A teammate beyond `within`, or the UAV itself in the team, does not count.
  EXPECT_FALSE(closes_in(2, Vec2::Zero(), Vec2(0.1, 0.0), {{1, Vec2(5.3, 0.0), kNoTarget}}, 5.225));
  EXPECT_FALSE(closes_in(1, Vec2(5.0, 0.0), Vec2(4.9, 0.0), near, 5.225));
}

TEST(KeepApart, TwoUavsThatDoNotCloseInKeepTheirDistance) {
  // GIVEN a pair 5.1 m apart and every pair of steps of at most 0.1 m (Vmax dt) in 16
  //       directions each
  // WHEN neither step closes in (as both UAVs check)
  // THEN the new distance is at least the old one.
  const Vec2 a(0.0, 0.0), b(5.1, 0.0);
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; j < 16; ++j) {
      const Vec2 da = 0.1 * Vec2(std::cos(kPi * i / 8.0), std::sin(kPi * i / 8.0));
      const Vec2 db = 0.1 * Vec2(std::cos(kPi * j / 8.0), std::sin(kPi * j / 8.0));
      if (closes_in(1, a, a + da, {{2, b, kNoTarget}}, 5.225)) continue;
      if (closes_in(2, b, b + db, {{1, a, kNoTarget}}, 5.225)) continue;
      EXPECT_GE(((a + da) - (b + db)).norm(), 5.1 - 1e-12) << i << " " << j;
    }
  }
}

}  // namespace
}  // namespace uavcov
