// Ground truth of a target's motion: about constant speed along its path.
#include "target_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace uavcov {
namespace {

// Square loop of side 10 (L = 40), nominal 0.5 m/s, starting a quarter of the way round.
TargetSpec square_target(double variation) {
  TargetSpec t;
  t.id = 4;
  t.path.kind = PathKind::loop;
  t.path.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0), Vec2(0.0, 10.0)};
  t.speed = 0.5;
  t.phase = 0.25;
  t.speed_variation = variation;
  return t;
}

TEST(TargetMotion, PhaseSetsTheStartingPoint) {
  // phase 0.25 of a 40 m period: arc(0) = 10, the corner (10, 0).
  const TargetMotion m(square_target(0.2), 7);
  EXPECT_DOUBLE_EQ(m.arc(0.0), 10.0);
  EXPECT_NEAR(m.position(0.0).x(), 10.0, 1e-12);
  EXPECT_NEAR(m.position(0.0).y(), 0.0, 1e-12);
}

TEST(TargetMotion, WithoutVariationTheSpeedIsExactlyNominal) {
  // arc(t) = 10 + 0.5 t: at t = 30, s = 25, the point (5, 10) on the third side.
  const TargetMotion m(square_target(0.0), 7);
  EXPECT_DOUBLE_EQ(m.speed(12.3), 0.5);
  EXPECT_NEAR(m.arc(30.0), 25.0, 1e-12);
  EXPECT_NEAR(m.position(30.0).x(), 5.0, 1e-12);
  EXPECT_NEAR(m.position(30.0).y(), 10.0, 1e-12);
  EXPECT_NEAR(m.velocity(30.0).x(), -0.5, 1e-12);
  EXPECT_NEAR(m.velocity(30.0).y(), 0.0, 1e-12);
}

TEST(TargetMotion, SpeedStaysWithinNominalTimesOnePlusMinusVariation) {
  // v0 = 0.5, variation 0.2: the speed lives in [0.4, 0.6]. The fluctuation period is drawn in
  // [60, 180] s, so 600 s sweeps the whole band: it gets near both ends.
  const TargetMotion m(square_target(0.2), 7);
  double lo = 1e9;
  double hi = -1e9;
  for (int i = 0; i <= 6000; ++i) {
    const double t = 0.1 * i;
    const double v = m.speed(t);
    ASSERT_GE(v, 0.4 - 1e-12) << "t = " << t;
    ASSERT_LE(v, 0.6 + 1e-12) << "t = " << t;
    ASSERT_NEAR(m.velocity(t).norm(), v, 1e-12) << "t = " << t;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_LT(lo, 0.41);
  EXPECT_GT(hi, 0.59);
}

TEST(TargetMotion, ArcIsTheIntegralOfSpeed) {
  // arc(t) - arc(0) against Simpson's rule on speed() with h = 0.05 s over [0, 300] s. Simpson's
  // error for a sinusoid of period >= 60 s at this step is below 1e-9.
  const TargetMotion m(square_target(0.3), 11);
  const double h = 0.05;
  double integral = 0.0;
  for (int i = 0; i < 6000; i += 2) {
    const double t0 = h * i;
    integral += h / 3.0 * (m.speed(t0) + 4.0 * m.speed(t0 + h) + m.speed(t0 + 2.0 * h));
    if ((i + 2) % 600 == 0) {  // every 30 s
      ASSERT_NEAR(m.arc(t0 + 2.0 * h) - m.arc(0.0), integral, 1e-8) << "t = " << t0 + 2.0 * h;
    }
  }
  // And the arc is not simply nominal * t: somewhere in 300 s the fluctuation (amplitude
  // v0 a / w >= 0.5 * 0.3 / (2 pi / 60) = 1.4 m) shows by more than 0.1 m.
  double largest = 0.0;
  for (double t = 0.0; t <= 300.0; t += 1.0) {
    largest = std::max(largest, std::abs(m.arc(t) - m.arc(0.0) - 0.5 * t));
  }
  EXPECT_GT(largest, 0.1);
}

TEST(TargetMotion, SameSeedSameMotionOtherSeedOtherMotion) {
  const TargetMotion a(square_target(0.2), 7);
  const TargetMotion b(square_target(0.2), 7);
  const TargetMotion c(square_target(0.2), 8);
  bool differs = false;
  for (double t = 0.0; t < 200.0; t += 10.0) {
    EXPECT_EQ(a.arc(t), b.arc(t));
    differs = differs || a.speed(t) != c.speed(t);
  }
  EXPECT_TRUE(differs);
}

TEST(TargetMotion, PolylineStops) {
  // (0, 0) -> (10, 0) at 1 m/s, no variation: it reaches (10, 0) at t = 10 and stays.
  TargetSpec t;
  t.id = 1;
  t.path.kind = PathKind::polyline;
  t.path.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0)};
  t.speed = 1.0;
  t.phase = 0.0;
  t.speed_variation = 0.0;
  const TargetMotion m(t, 1);
  EXPECT_NEAR(m.position(4.0).x(), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.speed(4.0), 1.0);
  EXPECT_NEAR(m.position(20.0).x(), 10.0, 1e-12);
  EXPECT_NEAR(m.position(20.0).y(), 0.0, 1e-12);
  EXPECT_EQ(m.speed(20.0), 0.0);
  EXPECT_EQ(m.velocity(20.0), Vec2::Zero());
}

TEST(TargetMotion, BackAndForthReversesTheVelocity) {
  // (0, 0) -> (10, 0) back and forth at 1 m/s: out for 10 s, back for 10 s.
  TargetSpec t;
  t.id = 2;
  t.path.kind = PathKind::back_and_forth;
  t.path.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0)};
  t.speed = 1.0;
  t.speed_variation = 0.0;
  const TargetMotion m(t, 1);
  EXPECT_NEAR(m.velocity(5.0).x(), 1.0, 1e-12);
  EXPECT_NEAR(m.position(15.0).x(), 5.0, 1e-12);
  EXPECT_NEAR(m.velocity(15.0).x(), -1.0, 1e-12);
  EXPECT_NEAR(m.position(25.0).x(), 5.0, 1e-12);
  EXPECT_NEAR(m.velocity(25.0).x(), 1.0, 1e-12);
}

TEST(TargetMotion, CircleVelocityIsTangent) {
  // Clockwise circle centre (0, 0), r = 5, 0.5 m/s: at t = 0 at (5, 0) moving (0, -0.5).
  TargetSpec t;
  t.id = 3;
  t.path.kind = PathKind::circle;
  t.path.center = Vec2::Zero();
  t.path.radius = 5.0;
  t.path.clockwise = true;
  t.speed = 0.5;
  t.speed_variation = 0.0;
  const TargetMotion m(t, 1);
  EXPECT_NEAR(m.position(0.0).x(), 5.0, 1e-12);
  EXPECT_NEAR(m.velocity(0.0).x(), 0.0, 1e-12);
  EXPECT_NEAR(m.velocity(0.0).y(), -0.5, 1e-12);
  for (double time : {3.0, 17.0, 60.0}) {
    EXPECT_NEAR(m.position(time).norm(), 5.0, 1e-12);
    EXPECT_NEAR(m.position(time).dot(m.velocity(time)), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace uavcov
