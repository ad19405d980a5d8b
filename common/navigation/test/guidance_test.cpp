// The sliding-mode guidance law of section 4.2: F (9), g (10), u (11), v (12), and its sampled
// form sliding_mode_step().
#include "guidance.hpp"

#include "kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavcov {
namespace {

constexpr double kVmax = 1.0;
constexpr double kUmax = 0.2;
constexpr double kDt = 0.1;

double heading_angle(const Vec2& h) { return std::atan2(h.y(), h.x()); }

// Unsigned angle between two non-zero vectors.
double angle_between(const Vec2& a, const Vec2& b) {
  return std::atan2(std::abs(cross(a, b)), a.dot(b));
}

// ---------------------------------------------------------------------------------------------
// F (9): f = x2 - (x1, x2) x1; F = f / |f|, or 0 when f = 0.

TEST(GuidanceF, OrthogonalVectors) {
  // x1 = (1, 0), x2 = (0, 3): (x1, x2) = 0, f = (0, 3), F = (0, 1).
  const Vec2 v = F(Vec2(1.0, 0.0), Vec2(0.0, 3.0));
  EXPECT_DOUBLE_EQ(v.x(), 0.0);
  EXPECT_DOUBLE_EQ(v.y(), 1.0);
}

TEST(GuidanceF, ObliqueVectors) {
  // x1 = (0.6, 0.8), x2 = (1, 0): (x1, x2) = 0.6, f = (1 - 0.36, -0.48) = (0.64, -0.48),
  // |f| = 0.8, F = (0.8, -0.6): orthogonal to x1 (0.48 - 0.48 = 0), on x2's side.
  const Vec2 v = F(Vec2(0.6, 0.8), Vec2(1.0, 0.0));
  EXPECT_NEAR(v.x(), 0.8, 1e-15);
  EXPECT_NEAR(v.y(), -0.6, 1e-15);
  EXPECT_NEAR(v.dot(Vec2(0.6, 0.8)), 0.0, 1e-15);
  // Obtuse: x1 = (0, 1), x2 = (2, -1): (x1, x2) = -1, f = (2, -1) + (0, 1) = (2, 0), F = (1, 0).
  const Vec2 w = F(Vec2(0.0, 1.0), Vec2(2.0, -1.0));
  EXPECT_NEAR(w.x(), 1.0, 1e-15);
  EXPECT_NEAR(w.y(), 0.0, 1e-15);
  // Magnitude of x2 does not matter: (1, 0) and (1, 1) or (7, 7) give (0, 1).
  const Vec2 z = F(Vec2(1.0, 0.0), Vec2(7.0, 7.0));
  EXPECT_NEAR(z.x(), 0.0, 1e-15);
  EXPECT_NEAR(z.y(), 1.0, 1e-15);
}

TEST(GuidanceF, CollinearIsZero) {
  // x2 = 5 x1: f = (5, 0) - 5 (1, 0) = 0.
  EXPECT_EQ(F(Vec2(1.0, 0.0), Vec2(5.0, 0.0)), Vec2::Zero());
  // Collinear up to rounding (x2 = 3 x1 with x1 not axis-aligned) counts as collinear too.
  EXPECT_EQ(F(Vec2(0.6, 0.8), Vec2(1.8, 2.4)), Vec2::Zero());
}

TEST(GuidanceF, OppositeIsZero) {
  // x2 = -2 x1: f = (-2, 0) - (-2)(1, 0) = 0.
  EXPECT_EQ(F(Vec2(1.0, 0.0), Vec2(-2.0, 0.0)), Vec2::Zero());
  EXPECT_EQ(F(Vec2(0.6, 0.8), Vec2(-0.6, -0.8)), Vec2::Zero());
}

TEST(GuidanceF, NonZeroResultIsUnit) {
  for (const Vec2& x2 : {Vec2(1.0, 1e-3), Vec2(-3.0, 0.5), Vec2(0.01, -40.0)}) {
    EXPECT_NEAR(F(Vec2(1.0, 0.0), x2).norm(), 1.0, 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// g (10): +1 when (x1, x2) > 0, otherwise -1.

TEST(GuidanceG, SignOfTheScalarProduct) {
  EXPECT_EQ(g(Vec2(1.0, 0.0), Vec2(1.0, 5.0)), 1.0);     // (x1, x2) = 1
  EXPECT_EQ(g(Vec2(1.0, 0.0), Vec2(-1.0, 5.0)), -1.0);   // -1
  EXPECT_EQ(g(Vec2(1.0, 0.0), Vec2(-3.0, 0.0)), -1.0);   // opposite
  EXPECT_EQ(g(Vec2(1.0, 0.0), Vec2(1e-300, 1.0)), 1.0);  // barely positive still counts
}

TEST(GuidanceG, ZeroScalarProductGivesMinusOne) {
  // (x1, x2) = 0 falls in the "<= 0" case of (10).
  EXPECT_EQ(g(Vec2(1.0, 0.0), Vec2(0.0, 1.0)), -1.0);
  EXPECT_EQ(g(Vec2(0.6, 0.8), Vec2(-0.8, 0.6)), -1.0);
  EXPECT_EQ(g(Vec2(1.0, 0.0), Vec2::Zero()), -1.0);
}

// ---------------------------------------------------------------------------------------------
// (11)-(12).

TEST(SlidingModeLaw, TargetAheadFliesForwardAndTurnsTowardsIt) {
  // h = (1, 0), a = (10, 10): g = +1, F = (0, 1): v = +1, u = 0.2 (0, 1) (counter-clockwise,
  // towards the target on the left).
  const ControlInput left = sliding_mode_law(Vec2(1.0, 0.0), Vec2(10.0, 10.0), kVmax, kUmax);
  EXPECT_EQ(left.speed, kVmax);
  EXPECT_NEAR(left.turn.x(), 0.0, 1e-15);
  EXPECT_NEAR(left.turn.y(), 0.2, 1e-15);
  EXPECT_GT(signed_turn_rate(Vec2(1.0, 0.0), left.turn), 0.0);
  // On the right: a = (10, -10) turns clockwise.
  const ControlInput right = sliding_mode_law(Vec2(1.0, 0.0), Vec2(10.0, -10.0), kVmax, kUmax);
  EXPECT_EQ(right.speed, kVmax);
  EXPECT_NEAR(right.turn.y(), -0.2, 1e-15);
}

TEST(SlidingModeLaw, TargetBehindBacksAndTurnsMinusHTowardsIt) {
  // h = (1, 0), a = (-10, 10): (h, a) = -10 so g = -1, v = -1. F(h, a) = (0, 1), so
  // u = 0.2 * (-1) * (0, 1) = (0, -0.2): h turns clockwise, which turns -h = (-1, 0)
  // counter-clockwise, towards a (Remark 1).
  const Vec2 h(1.0, 0.0);
  const Vec2 a(-10.0, 10.0);
  const ControlInput c = sliding_mode_law(h, a, kVmax, kUmax);
  EXPECT_EQ(c.speed, -kVmax);
  EXPECT_NEAR(c.turn.x(), 0.0, 1e-15);
  EXPECT_NEAR(c.turn.y(), -0.2, 1e-15);
  // One step later -h is nearer to a's direction than before.
  const UnicycleState next = integrate({Vec2::Zero(), h}, c, kDt);
  EXPECT_LT(angle_between(-next.heading, a), angle_between(-h, a));
}

TEST(SlidingModeLaw, PerpendicularTargetIsTreatedAsBehind) {
  // a exactly abeam: (h, a) = 0, so v = -Vmax and u turns -h towards a (h away from it).
  const ControlInput c = sliding_mode_law(Vec2(1.0, 0.0), Vec2(0.0, 5.0), kVmax, kUmax);
  EXPECT_EQ(c.speed, -kVmax);
  EXPECT_NEAR(c.turn.y(), -0.2, 1e-15);
}

TEST(SlidingModeLaw, RemarkOneBacksOntoATargetBehindWithoutACircle) {
  // GIVEN the UAV at 0 heading (1, 0) and a target behind it at (-10, 2), 10.2 m away
  // WHEN the paper's law is applied (sampled every 0.1 s)
  // THEN it flies backwards the whole way (v = -Vmax), -h swings onto a by about
  //      atan(2/10) = 0.197 rad, h never turns more than that (no circle), and the UAV is on the
  //      target after about 10.2 s / 1 m/s plus the short alignment.
  const Vec2 target(-10.0, 2.0);
  UnicycleState s{Vec2::Zero(), Vec2(1.0, 0.0)};
  int steps = 0;
  double previous_distance = (target - s.position).norm();
  for (; steps < 200 && (target - s.position).norm() > 0.5; ++steps) {
    const ControlInput c =
        constrain(sliding_mode_law(s.heading, target - s.position, kVmax, kUmax), s.heading,
                  kVmax, kUmax);
    ASSERT_EQ(c.speed, -kVmax) << "step " << steps;
    s = integrate(s, c, kDt);
    const double angle = heading_angle(s.heading);
    // h ends near atan2(-2, 10) = -0.197 rad; one sampled step of chattering is 0.02 rad.
    ASSERT_GT(angle, -0.25) << "step " << steps;
    ASSERT_LT(angle, 0.03) << "step " << steps;
    const double distance = (target - s.position).norm();
    ASSERT_LT(distance, previous_distance) << "step " << steps;
    previous_distance = distance;
  }
  EXPECT_LE((target - s.position).norm(), 0.5);
  EXPECT_LT(steps, 115);  // 11.5 s
  EXPECT_NEAR(heading_angle(s.heading), std::atan2(-2.0, 10.0), 0.03);
}

// ---------------------------------------------------------------------------------------------
// sliding_mode_step(): the turn stops on the line of sight instead of overshooting it.

TEST(SlidingModeStep, FarFromTheLineOfSightTurnsAtUmax) {
  const ControlInput c = sliding_mode_step(Vec2(1.0, 0.0), Vec2(10.0, 10.0), kVmax, kUmax, kDt);
  EXPECT_EQ(c.speed, kVmax);
  EXPECT_NEAR(c.turn.norm(), kUmax, 1e-15);
  EXPECT_GT(signed_turn_rate(Vec2(1.0, 0.0), c.turn), 0.0);
}

TEST(SlidingModeStep, NearTheLineOfSightTurnsOnlyWhatRemains) {
  // h = (1, 0), a = (100, 1): the angle is atan(0.01) = 0.0099996667 rad < Umax dt = 0.02, so
  // the rate is 0.0099996667 / 0.1 = 0.099996667 rad/s, counter-clockwise.
  const ControlInput ahead = sliding_mode_step(Vec2(1.0, 0.0), Vec2(100.0, 1.0), kVmax, kUmax, kDt);
  EXPECT_EQ(ahead.speed, kVmax);
  EXPECT_NEAR(signed_turn_rate(Vec2(1.0, 0.0), ahead.turn), 0.099996666866652, 1e-12);
  // Behind: a = (-100, 1), travel = -h; same angle, and the rate is clockwise for h.
  const ControlInput behind =
      sliding_mode_step(Vec2(1.0, 0.0), Vec2(-100.0, 1.0), kVmax, kUmax, kDt);
  EXPECT_EQ(behind.speed, -kVmax);
  EXPECT_NEAR(signed_turn_rate(Vec2(1.0, 0.0), behind.turn), -0.099996666866652, 1e-12);
}

TEST(SlidingModeStep, OnTheLineOfSightDoesNotTurn) {
  const ControlInput c = sliding_mode_step(Vec2(0.6, 0.8), Vec2(6.0, 8.0), kVmax, kUmax, kDt);
  EXPECT_EQ(c.speed, kVmax);
  EXPECT_EQ(c.turn, Vec2::Zero());
  // Zero distance: nothing to turn towards.
  const ControlInput here = sliding_mode_step(Vec2(1.0, 0.0), Vec2::Zero(), kVmax, kUmax, kDt);
  EXPECT_EQ(here.turn, Vec2::Zero());
  EXPECT_LE(std::abs(here.speed), kVmax);
}

TEST(SlidingModeStep, NeverOvershootsTheLineOfSight) {
  // GIVEN the UAV at 0 heading (1, 0), a stationary target at (10, 100), 1.47 rad to the left
  // WHEN sliding_mode_step drives it for 15 s
  // THEN the angle between h and a decreases monotonically to ~0 in about 1.47 / 0.2 = 7.4 s,
  //      the target never passes to the right of h (no overshoot), and once aligned the turn
  //      rate does not change sign (no chattering).
  const Vec2 target(10.0, 100.0);
  UnicycleState s{Vec2::Zero(), Vec2(1.0, 0.0)};
  double previous = angle_between(s.heading, target - s.position);
  int sign_changes = 0;
  double last_sign = 0.0;
  int aligned_at = -1;
  for (int i = 0; i < 150; ++i) {
    const ControlInput c = constrain(
        sliding_mode_step(s.heading, target - s.position, kVmax, kUmax, kDt), s.heading, kVmax,
        kUmax);
    ASSERT_EQ(c.speed, kVmax);
    const double rate = signed_turn_rate(s.heading, c.turn);
    if (std::abs(rate) > 1e-12) {
      const double sign = rate > 0.0 ? 1.0 : -1.0;
      if (last_sign != 0.0 && sign != last_sign) ++sign_changes;
      last_sign = sign;
    }
    s = integrate(s, c, kDt);
    const Vec2 a = target - s.position;
    const double angle = angle_between(s.heading, a);
    ASSERT_LE(angle, previous + 1e-12) << "step " << i;
    ASSERT_GE(cross(s.heading, a), -1e-9) << "overshoot at step " << i;
    if (aligned_at < 0 && angle < 1e-9) aligned_at = i;
    previous = angle;
  }
  EXPECT_EQ(sign_changes, 0);
  ASSERT_GE(aligned_at, 0);
  EXPECT_GE(aligned_at, 70);  // it cannot turn 1.47 rad faster than Umax allows
  EXPECT_LE(aligned_at, 80);
  EXPECT_LT(previous, 1e-9);
}

TEST(SlidingModeStep, TheRawLawChattersWhereTheStepDoesNot) {
  // The reason sliding_mode_step exists: the sampled law keeps turning Umax after alignment.
  // Aligned exactly up to rounding on (100, 1e-3): the raw law still commands 0.2 rad/s.
  const Vec2 h(1.0, 0.0);
  const Vec2 a(100.0, 1e-3);
  EXPECT_NEAR(sliding_mode_law(h, a, kVmax, kUmax).turn.norm(), kUmax, 1e-15);
  // The step turns exactly the remaining 1e-5 rad: 1e-4 rad/s.
  EXPECT_NEAR(signed_turn_rate(h, sliding_mode_step(h, a, kVmax, kUmax, kDt).turn), 1e-4, 1e-12);
}

}  // namespace
}  // namespace uavcov
