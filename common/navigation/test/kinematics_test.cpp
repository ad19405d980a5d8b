// The UAV model (1)-(4): constrain() and the exact integrator.
#include "kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavcov {
namespace {

constexpr double kVmax = 1.0;
constexpr double kUmax = 0.2;

// ---------------------------------------------------------------------------------------------
// constrain(): (3) |u| <= Umax, v in [-Vmax, Vmax]; (4) (h, u) = 0.

TEST(Constrain, ClipsSpeedToBothBounds) {
  const Vec2 h(1.0, 0.0);
  EXPECT_DOUBLE_EQ(constrain({3.0, Vec2::Zero()}, h, kVmax, kUmax).speed, 1.0);
  EXPECT_DOUBLE_EQ(constrain({-5.0, Vec2::Zero()}, h, kVmax, kUmax).speed, -1.0);
  // Inside the bounds the speed is untouched.
  EXPECT_DOUBLE_EQ(constrain({0.4, Vec2::Zero()}, h, kVmax, kUmax).speed, 0.4);
  EXPECT_DOUBLE_EQ(constrain({-0.7, Vec2::Zero()}, h, kVmax, kUmax).speed, -0.7);
}

TEST(Constrain, RemovesTheComponentAlongHeadingThenClipsTheNorm) {
  // GIVEN h = (1, 0) and a command u = (0.3, 0.4)
  // WHEN constrained
  // THEN the part along h (0.3) goes, leaving (0, 0.4), whose norm 0.4 > 0.2 is scaled to
  //      (0, 0.2).
  const ControlInput c = constrain({0.0, Vec2(0.3, 0.4)}, Vec2(1.0, 0.0), kVmax, kUmax);
  EXPECT_NEAR(c.turn.x(), 0.0, 1e-15);
  EXPECT_NEAR(c.turn.y(), 0.2, 1e-15);
}

TEST(Constrain, ObliqueHeadingGivesAnOrthogonalTurnOfNormUmax) {
  // h = (1, 1)/sqrt2, command (1, 0): (u, h) h = (1/2, 1/2), leaving (1/2, -1/2) of norm
  // 0.7071 > 0.2, scaled to 0.2 (1, -1)/sqrt2 = (0.141421356, -0.141421356).
  const Vec2 h = Vec2(1.0, 1.0) / std::sqrt(2.0);
  const ControlInput c = constrain({0.0, Vec2(1.0, 0.0)}, h, kVmax, kUmax);
  EXPECT_NEAR(c.turn.dot(h), 0.0, 1e-15);  // (4)
  EXPECT_NEAR(c.turn.norm(), 0.2, 1e-15);  // (3)
  EXPECT_NEAR(c.turn.x(), 0.141421356237, 1e-12);
  EXPECT_NEAR(c.turn.y(), -0.141421356237, 1e-12);
}

TEST(Constrain, LeavesAnAdmissibleTurnAlone) {
  // h = (0, 1), u = (0.05, 0): already orthogonal and within Umax.
  const ControlInput c = constrain({0.5, Vec2(0.05, 0.0)}, Vec2(0.0, 1.0), kVmax, kUmax);
  EXPECT_DOUBLE_EQ(c.turn.x(), 0.05);
  EXPECT_DOUBLE_EQ(c.turn.y(), 0.0);
  EXPECT_DOUBLE_EQ(c.speed, 0.5);
}

TEST(SignedTurnRate, CounterClockwiseIsPositive) {
  const Vec2 h(1.0, 0.0);  // perp(h) = (0, 1)
  EXPECT_DOUBLE_EQ(signed_turn_rate(h, Vec2(0.0, 0.2)), 0.2);
  EXPECT_DOUBLE_EQ(signed_turn_rate(h, Vec2(0.0, -0.2)), -0.2);
  // h = (0, 1): perp(h) = (-1, 0), so u = (-0.1, 0) turns counter-clockwise.
  EXPECT_DOUBLE_EQ(signed_turn_rate(Vec2(0.0, 1.0), Vec2(-0.1, 0.0)), 0.1);
}

// ---------------------------------------------------------------------------------------------
// integrate(): exact arcs.

// u held constant in the body frame: rate * perp(h) for the current h.
ControlInput body_turn(const Vec2& heading, double speed, double rate) {
  return {speed, rate * perpendicular(heading)};
}

TEST(Integrate, QuarterCircleInOneStepMatchesTheClosedFormArc) {
  // GIVEN p = 0, h = (1, 0), v = 1 m/s, rate = +0.2 rad/s: a circle of radius v/rate = 5 m
  //       centred at (0, 5).
  // WHEN integrated over a quarter turn, t = (pi/2) / 0.2 = 7.8539816 s
  // THEN p = (5 sin(pi/2), 5 (1 - cos(pi/2))) = (5, 5) and h = (0, 1).
  const UnicycleState start{Vec2::Zero(), Vec2(1.0, 0.0)};
  const double quarter = (kPi / 2.0) / 0.2;
  const UnicycleState end = integrate(start, body_turn(start.heading, 1.0, 0.2), quarter);
  EXPECT_NEAR(end.position.x(), 5.0, 1e-12);
  EXPECT_NEAR(end.position.y(), 5.0, 1e-12);
  EXPECT_NEAR(end.heading.x(), 0.0, 1e-12);
  EXPECT_NEAR(end.heading.y(), 1.0, 1e-12);
}

TEST(Integrate, QuarterCircleInManyStepsMatchesTheClosedFormArc) {
  // Same arc in 1000 steps: each step is exact, so the steps compose to the same (5, 5).
  UnicycleState s{Vec2::Zero(), Vec2(1.0, 0.0)};
  const double quarter = (kPi / 2.0) / 0.2;
  for (int i = 0; i < 1000; ++i) s = integrate(s, body_turn(s.heading, 1.0, 0.2), quarter / 1000);
  EXPECT_NEAR(s.position.x(), 5.0, 1e-10);
  EXPECT_NEAR(s.position.y(), 5.0, 1e-10);
  EXPECT_NEAR(s.heading.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.heading.y(), 1.0, 1e-12);
  // Half-way (an eighth of the circle) the closed form is (5 sin(pi/4), 5 (1 - cos(pi/4)))
  // = (3.5355339, 1.4644661).
  UnicycleState h{Vec2::Zero(), Vec2(1.0, 0.0)};
  for (int i = 0; i < 500; ++i) h = integrate(h, body_turn(h.heading, 1.0, 0.2), quarter / 1000);
  EXPECT_NEAR(h.position.x(), 3.5355339059, 1e-9);
  EXPECT_NEAR(h.position.y(), 1.4644660941, 1e-9);
}

TEST(Integrate, ClockwiseQuarterCircle) {
  // rate = -0.2: circle centred at (0, -5); a quarter turn ends at (5, -5) heading (0, -1).
  const UnicycleState start{Vec2::Zero(), Vec2(1.0, 0.0)};
  const UnicycleState end =
      integrate(start, body_turn(start.heading, 1.0, -0.2), (kPi / 2.0) / 0.2);
  EXPECT_NEAR(end.position.x(), 5.0, 1e-12);
  EXPECT_NEAR(end.position.y(), -5.0, 1e-12);
  EXPECT_NEAR(end.heading.x(), 0.0, 1e-12);
  EXPECT_NEAR(end.heading.y(), -1.0, 1e-12);
}

TEST(Integrate, NegativeSpeedBacksAlongTheMirroredArc) {
  // v = -1, rate = +0.2, a quarter turn: p' = -h, so p = -(5 h0 + 5 perp(h0)) = (-5, -5);
  // the heading still turns counter-clockwise to (0, 1).
  const UnicycleState start{Vec2::Zero(), Vec2(1.0, 0.0)};
  const UnicycleState end =
      integrate(start, body_turn(start.heading, -1.0, 0.2), (kPi / 2.0) / 0.2);
  EXPECT_NEAR(end.position.x(), -5.0, 1e-12);
  EXPECT_NEAR(end.position.y(), -5.0, 1e-12);
  EXPECT_NEAR(end.heading.x(), 0.0, 1e-12);
  EXPECT_NEAR(end.heading.y(), 1.0, 1e-12);
}

TEST(Integrate, ZeroTurnIsAStraightLine) {
  // p = (1, 2), h = (0.6, 0.8), v = 2, dt = 3: p' = (1, 2) + 6 (0.6, 0.8) = (4.6, 6.8).
  const UnicycleState start{Vec2(1.0, 2.0), Vec2(0.6, 0.8)};
  const UnicycleState end = integrate(start, {2.0, Vec2::Zero()}, 3.0);
  EXPECT_NEAR(end.position.x(), 4.6, 1e-14);
  EXPECT_NEAR(end.position.y(), 6.8, 1e-14);
  EXPECT_NEAR(end.heading.x(), 0.6, 1e-15);
  EXPECT_NEAR(end.heading.y(), 0.8, 1e-15);
}

TEST(Integrate, ZeroSpeedTurnsOnTheSpot) {
  // v = 0, rate 0.2 for 5 s: the heading turns 1 rad, the position stays.
  const UnicycleState start{Vec2(3.0, -4.0), Vec2(1.0, 0.0)};
  const UnicycleState end = integrate(start, body_turn(start.heading, 0.0, 0.2), 5.0);
  EXPECT_EQ(end.position, start.position);
  EXPECT_NEAR(end.heading.x(), std::cos(1.0), 1e-14);
  EXPECT_NEAR(end.heading.y(), std::sin(1.0), 1e-14);
}

TEST(Integrate, TinyAngleBranchIsContinuousWithTheArc) {
  // The integrator switches to a series when |rate dt| <= 1e-6. On both sides of the switch the
  // displacement (v = 1, dt = 0.1, h = (1, 0)) must be the arc's: along = dt (1 - a^2/6),
  // side = dt (a/2 - a^3/24) for a = rate dt (Taylor series of sin(a)/rate and
  // (1 - cos(a))/rate). side is ~5e-8 m here; a wrong series (a instead of a/2, or no side
  // term at all) is off by ~5e-8, far outside the tolerance.
  const double dt = 0.1;
  for (double a : {1e-9, 5e-7, 0.999999e-6, 1.0e-6, 1.000001e-6, 2e-6, 1e-5}) {
    const double rate = a / dt;
    const UnicycleState end =
        integrate({Vec2::Zero(), Vec2(1.0, 0.0)}, {1.0, Vec2(0.0, rate)}, dt);
    const double along = dt * (1.0 - a * a / 6.0);
    const double side = dt * (a / 2.0 - a * a * a / 24.0);
    EXPECT_NEAR(end.position.x(), along, 1e-16) << "a = " << a;
    // Relative to the (tiny) sideways displacement: 1e-3 of it.
    EXPECT_NEAR(end.position.y(), side, 1e-3 * side) << "a = " << a;
    EXPECT_NEAR(end.heading.y(), std::sin(a), 1e-18) << "a = " << a;
  }
  // And the two sides of the switch agree with each other. Just above the switch the general
  // branch computes 1 - cos(a) ~ 5e-13 by cancellation (cos(a) rounds to a multiple of 1.1e-16),
  // which costs up to ~5.5e-12 m of the ~5e-8 m sideways step: that, not 1e-14, is the bound.
  const auto side_at = [&](double a) {
    return integrate({Vec2::Zero(), Vec2(1.0, 0.0)}, {1.0, Vec2(0.0, a / dt)}, dt).position.y();
  };
  EXPECT_NEAR(side_at(0.9999999e-6), side_at(1.0000001e-6), 1e-11);
}

TEST(Integrate, HeadingStaysUnitOver5000StepsWithAlternatingTurns) {
  // 5000 steps of 0.1 s = 500 s. Pattern of 4 steps: +0.2, +0.2, +0.2, -0.2 rad/s, i.e. a net
  // +0.2 * 0.1 * 2 = 0.04 rad per pattern; 1250 patterns turn the heading by exactly 50 rad.
  UnicycleState s{Vec2(10.0, 10.0), Vec2(1.0, 0.0)};
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const double rate = (i % 4 == 3) ? -0.2 : 0.2;
    s = integrate(s, body_turn(s.heading, 1.0, rate), 0.1);
    worst = std::max(worst, std::abs(s.heading.norm() - 1.0));
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_NEAR(s.heading.x(), std::cos(50.0), 1e-10);
  EXPECT_NEAR(s.heading.y(), std::sin(50.0), 1e-10);
}

TEST(Integrate, RenormalisesAHeadingThatArrivesSlightlyOffUnit) {
  // A heading that went through single precision (a wire message, a restarted UAV's pose):
  // (0.6f, 0.8f) has norm 1.0000000238. One step later |h| = 1 to rounding, turning or not.
  const Vec2 h(static_cast<double>(0.6f), static_cast<double>(0.8f));
  ASSERT_GT(std::abs(h.norm() - 1.0), 1e-8);
  const UnicycleState straight = integrate({Vec2::Zero(), h}, {1.0, Vec2::Zero()}, 0.1);
  EXPECT_NEAR(straight.heading.norm(), 1.0, 1e-15);
  const UnicycleState turning = integrate({Vec2::Zero(), h}, {1.0, 0.2 * perpendicular(h)}, 0.1);
  EXPECT_NEAR(turning.heading.norm(), 1.0, 1e-15);
}

TEST(Integrate, HeadingStaysUnitWithAConstrainedCommandThatIsNotOrthogonal) {
  // The path every agent takes: an arbitrary command goes through constrain() first.
  UnicycleState s{Vec2::Zero(), Vec2(0.0, 1.0)};
  for (int i = 0; i < 5000; ++i) {
    const Vec2 raw = (i % 2 == 0) ? Vec2(0.7, 0.3) : Vec2(-0.2, 0.9);
    const ControlInput c = constrain({1.5, raw}, s.heading, kVmax, kUmax);
    ASSERT_NEAR(c.turn.dot(s.heading), 0.0, 1e-15);
    ASSERT_LE(c.turn.norm(), kUmax + 1e-15);
    s = integrate(s, c, 0.1);
    ASSERT_NEAR(s.heading.norm(), 1.0, 1e-12) << "step " << i;
  }
}

}  // namespace
}  // namespace uavcov
