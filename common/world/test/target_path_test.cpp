// Geometry of target paths: positions on the unfolded arc coordinate, and project().
#include "target_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace uavcov {
namespace {

void expect_point(const Vec2& actual, double x, double y, double tol = 1e-12) {
  EXPECT_NEAR(actual.x(), x, tol);
  EXPECT_NEAR(actual.y(), y, tol);
}

PathSpec polyline(std::vector<Vec2> points, PathKind kind = PathKind::polyline) {
  PathSpec s;
  s.kind = kind;
  s.points = std::move(points);
  return s;
}

PathSpec circle(const Vec2& center, double radius, bool clockwise) {
  PathSpec s;
  s.kind = PathKind::circle;
  s.center = center;
  s.radius = radius;
  s.clockwise = clockwise;
  return s;
}

// (0, 0) -> (10, 0) -> (10, 5): L = 10 + 5 = 15.
const std::vector<Vec2> kEll = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 5.0)};
// Square of side 10: as a loop L = 40 with the closing segment (0, 10) -> (0, 0).
const std::vector<Vec2> kSquare = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0),
                                   Vec2(0.0, 10.0)};

TEST(TargetPath, PolylinePositionsAndStop) {
  const TargetPath p(polyline(kEll));
  EXPECT_DOUBLE_EQ(p.length(), 15.0);
  EXPECT_DOUBLE_EQ(p.period(), 15.0);
  expect_point(p.position(0.0), 0.0, 0.0);
  expect_point(p.position(4.0), 4.0, 0.0);
  expect_point(p.position(10.0), 10.0, 0.0);
  expect_point(p.position(12.0), 10.0, 2.0);  // 2 m up the second segment
  expect_point(p.position(15.0), 10.0, 5.0);
  // An open polyline stops at its last point (no wrap, no reflection) ...
  expect_point(p.position(20.0), 10.0, 5.0);
  expect_point(p.position(1000.0), 10.0, 5.0);
  // ... and does not run before its first.
  expect_point(p.position(-3.0), 0.0, 0.0);
  expect_point(p.direction(4.0), 1.0, 0.0);
  expect_point(p.direction(12.0), 0.0, 1.0);
  EXPECT_TRUE(p.moving(0.0));
  EXPECT_TRUE(p.moving(14.9));
  EXPECT_FALSE(p.moving(15.0));
  EXPECT_FALSE(p.moving(20.0));
}

TEST(TargetPath, LoopIncludesTheClosingSegmentAndWraps) {
  const TargetPath p(polyline(kSquare, PathKind::loop));
  EXPECT_DOUBLE_EQ(p.length(), 40.0);
  EXPECT_DOUBLE_EQ(p.period(), 40.0);
  expect_point(p.position(25.0), 5.0, 10.0);  // third side, going -x
  expect_point(p.direction(25.0), -1.0, 0.0);
  // Closing segment (0, 10) -> (0, 0) spans s in [30, 40]: s = 35 is (0, 5), going -y.
  expect_point(p.position(35.0), 0.0, 5.0);
  expect_point(p.direction(35.0), 0.0, -1.0);
  // Wrap: 40 is the start again, 45 = 5, 125 = 5 (three laps), -5 = 35.
  expect_point(p.position(40.0), 0.0, 0.0);
  expect_point(p.position(45.0), 5.0, 0.0);
  expect_point(p.position(125.0), 5.0, 0.0);
  expect_point(p.position(-5.0), 0.0, 5.0);
  EXPECT_TRUE(p.moving(1e6));
}

TEST(TargetPath, BackAndForthReflectsAtTheEnds) {
  // (0, 0) -> (10, 0) -> (10, 10): L = 20, period 2 L = 40.
  const TargetPath p(polyline({Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0)},
                              PathKind::back_and_forth));
  EXPECT_DOUBLE_EQ(p.length(), 20.0);
  EXPECT_DOUBLE_EQ(p.period(), 40.0);
  // Forwards.
  expect_point(p.position(5.0), 5.0, 0.0);
  expect_point(p.direction(5.0), 1.0, 0.0);
  expect_point(p.position(15.0), 10.0, 5.0);
  expect_point(p.direction(15.0), 0.0, 1.0);
  // Backwards: s = 25 folds to 40 - 25 = 15, the same point, direction reversed.
  expect_point(p.position(25.0), 10.0, 5.0);
  expect_point(p.direction(25.0), 0.0, -1.0);
  // s = 35 folds to 5: (5, 0) going -x.
  expect_point(p.position(35.0), 5.0, 0.0);
  expect_point(p.direction(35.0), -1.0, 0.0);
  // Reflection at the far end: just before and just after s = 20 are mirror images.
  expect_point(p.position(19.5), 10.0, 9.5);
  expect_point(p.position(20.5), 10.0, 9.5);
  EXPECT_GT(p.direction(19.5).y(), 0.0);
  EXPECT_LT(p.direction(20.5).y(), 0.0);
  // And at the start: 40 and 45 go forwards again.
  expect_point(p.position(40.0), 0.0, 0.0);
  expect_point(p.position(45.0), 5.0, 0.0);
  expect_point(p.direction(45.0), 1.0, 0.0);
  EXPECT_TRUE(p.moving(1e6));
}

TEST(TargetPath, CounterClockwiseCircle) {
  // Centre (50, 50), r = 10: L = 20 pi; s starts at angle 0, i.e. (60, 50).
  const TargetPath p(circle(Vec2(50.0, 50.0), 10.0, false));
  EXPECT_NEAR(p.length(), 20.0 * kPi, 1e-12);
  expect_point(p.position(0.0), 60.0, 50.0);
  expect_point(p.direction(0.0), 0.0, 1.0);
  // A quarter, s = 5 pi: angle pi/2, (50, 60), direction (-1, 0).
  expect_point(p.position(5.0 * kPi), 50.0, 60.0);
  expect_point(p.direction(5.0 * kPi), -1.0, 0.0);
  // Wrap: one lap plus a quarter.
  expect_point(p.position(25.0 * kPi), 50.0, 60.0, 1e-11);
}

TEST(TargetPath, ClockwiseCircle) {
  const TargetPath p(circle(Vec2(50.0, 50.0), 10.0, true));
  expect_point(p.position(0.0), 60.0, 50.0);
  expect_point(p.direction(0.0), 0.0, -1.0);
  // A quarter clockwise: angle -pi/2, (50, 40), direction (-1, 0).
  expect_point(p.position(5.0 * kPi), 50.0, 40.0);
  expect_point(p.direction(5.0 * kPi), -1.0, 0.0);
}

TEST(TargetPath, RejectsDegeneratePaths) {
  EXPECT_THROW(TargetPath(circle(Vec2::Zero(), 0.0, false)), std::invalid_argument);
  EXPECT_THROW(TargetPath(polyline({Vec2(1.0, 1.0)})), std::invalid_argument);
  EXPECT_THROW(TargetPath(polyline({Vec2(1.0, 1.0), Vec2(1.0, 1.0), Vec2(2.0, 1.0)})),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// project(): nearest point, ties broken by the velocity.

TEST(TargetPathProject, PolylineNearestPoint) {
  const TargetPath p(polyline(kEll));
  // (4, 1): nearest is (4, 0), s = 4.
  EXPECT_NEAR(p.project(Vec2(4.0, 1.0), Vec2(1.0, 0.0)), 4.0, 1e-12);
  // (12, 3): second segment (10, 3) at 2 m beats (10, 0) at sqrt(13): s = 10 + 3 = 13.
  EXPECT_NEAR(p.project(Vec2(12.0, 3.0), Vec2::Zero()), 13.0, 1e-12);
  // Beyond the end: the end, s = 15.
  EXPECT_NEAR(p.project(Vec2(10.0, 9.0), Vec2(0.0, 1.0)), 15.0, 1e-12);
}

TEST(TargetPathProject, LoopClosingSegment) {
  const TargetPath p(polyline(kSquare, PathKind::loop));
  // (-1, 5) is 1 m off the closing segment at (0, 5): s = 35.
  EXPECT_NEAR(p.project(Vec2(-1.0, 5.0), Vec2(0.0, -1.0)), 35.0, 1e-12);
  // (1, -1): (1, 0) on the first side at 1 m beats (0, 0) at sqrt 2: s = 1.
  EXPECT_NEAR(p.project(Vec2(1.0, -1.0), Vec2(1.0, 0.0)), 1.0, 1e-12);
  // Half a millimetre up the closing segment, moving -y: the closing segment (s ~ 39.9995),
  // not the start of the first side, because the direction matches.
  EXPECT_NEAR(p.project(Vec2(0.0, 0.0005), Vec2(0.0, -0.5)), 39.9995, 1e-9);
}

TEST(TargetPathProject, BackAndForthPicksTheWayFromTheVelocity) {
  // (0, 0) -> (10, 0) -> (10, 10), L = 20: the point (5, 0) is s = 5 going out and
  // s = 2 L - 5 = 35 coming back.
  const TargetPath p(polyline({Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0)},
                              PathKind::back_and_forth));
  EXPECT_NEAR(p.project(Vec2(5.0, 0.0), Vec2(1.0, 0.0)), 5.0, 1e-12);
  EXPECT_NEAR(p.project(Vec2(5.0, 0.0), Vec2(-1.0, 0.0)), 35.0, 1e-12);
  // A noisy measurement off the path with a noisy velocity still reads the way right.
  EXPECT_NEAR(p.project(Vec2(5.0, 0.3), Vec2(-0.2, 0.05)), 35.0, 1e-12);
  EXPECT_NEAR(p.project(Vec2(5.0, 0.3), Vec2(0.2, -0.05)), 5.0, 1e-12);
  // (10, 5): s = 15 going up, 25 coming down.
  EXPECT_NEAR(p.project(Vec2(10.0, 5.0), Vec2(0.0, 1.0)), 15.0, 1e-12);
  EXPECT_NEAR(p.project(Vec2(10.0, 5.0), Vec2(0.0, -1.0)), 25.0, 1e-12);
  // Whatever is chosen lies on the path at the measured point, and moves with the velocity.
  const double s = p.project(Vec2(10.0, 5.0), Vec2(0.0, -1.0));
  expect_point(p.position(s), 10.0, 5.0);
  expect_point(p.direction(s), 0.0, -1.0);
}

TEST(TargetPathProject, Circle) {
  // Centre (50, 50), r = 10; (50, 65) is at angle pi/2, 5 m outside.
  const TargetPath ccw(circle(Vec2(50.0, 50.0), 10.0, false));
  EXPECT_NEAR(ccw.project(Vec2(50.0, 65.0), Vec2(-1.0, 0.0)), 5.0 * kPi, 1e-12);
  // Clockwise, angle pi/2 is reached after 3/4 of a lap: s = 15 pi.
  const TargetPath cw(circle(Vec2(50.0, 50.0), 10.0, true));
  const double s = cw.project(Vec2(50.0, 65.0), Vec2(1.0, 0.0));
  EXPECT_NEAR(s, 15.0 * kPi, 1e-12);
  expect_point(cw.position(s), 50.0, 60.0);
  // (40, 50) at angle pi: s = 10 pi both ways round.
  EXPECT_NEAR(ccw.project(Vec2(38.0, 50.0), Vec2::Zero()), 10.0 * kPi, 1e-12);
  EXPECT_NEAR(cw.project(Vec2(38.0, 50.0), Vec2::Zero()), 10.0 * kPi, 1e-12);
}

}  // namespace
}  // namespace uavcov

namespace uavcov {
namespace {

TEST(TargetPath, TheFoldIsTheRemainderBitForBit) {
  // GIVEN a loop (period L), a back-and-forth (period 2L) and a circle of lengths that are not
  // round in binary
  const std::vector<Vec2> crooked = {Vec2(0.3, 0.1), Vec2(10.7, 0.9), Vec2(6.1, 7.7)};
  for (const TargetPath& p : {TargetPath(polyline(crooked, PathKind::loop)),
                              TargetPath(polyline(crooked, PathKind::back_and_forth)),
                              TargetPath(circle(Vec2(3.0, 4.0), 2.7, false))}) {
    const double period = p.period();
    // WHEN asked at arcs over several periods, on both sides of every multiple of the period
    // (negative arcs go to std::fmod itself)
    std::vector<double> arcs;
    for (int i = 0; i <= 1000; ++i) arcs.push_back(period * i / 200.0 + 0.013 * i);
    for (int n = 1; n <= 5; ++n) {
      const double at = n * period;
      arcs.insert(arcs.end(), {at, std::nextafter(at, 0.0), std::nextafter(at, 1e300)});
    }
    // THEN the position is that of the arc's remainder by the period, as std::fmod gives it:
    // the fold's shortcut for the first two periods changes no bit
    for (const double s : arcs) {
      const double r = std::fmod(s, period);
      ASSERT_EQ(p.position(s), p.position(r)) << "s = " << s << ", period " << period;
      ASSERT_EQ(p.direction(s), p.direction(r)) << "s = " << s << ", period " << period;
    }
  }
}

}  // namespace
}  // namespace uavcov
