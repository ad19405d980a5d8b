// The boustrophedon baseline of figure 7.
#include "coverage_path.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace uavcov {
namespace {

TEST(Boustrophedon, HundredSquareSpacing40Margin20) {
  // x from 0 + 20 to 100 - 20 = [20, 80]; lanes from y = 20 every 40 while below 100 - 20 = 80:
  // 20, 60; then the last lane at 80. Alternating direction:
  // (20,20) (80,20) | (80,60) (20,60) | (20,80) (80,80).
  const std::vector<Vec2> w = boustrophedon({0.0, 0.0, 100.0, 100.0}, 40.0, 20.0);
  const std::vector<Vec2> expected = {Vec2(20.0, 20.0), Vec2(80.0, 20.0), Vec2(80.0, 60.0),
                                      Vec2(20.0, 60.0), Vec2(20.0, 80.0), Vec2(80.0, 80.0)};
  EXPECT_EQ(w, expected);
}

TEST(Boustrophedon, LaneLandingExactlyOnTheLastIsNotDuplicated) {
  // Spacing 30: 20, 50, and 80 is the last lane itself, once.
  const std::vector<Vec2> w = boustrophedon({0.0, 0.0, 100.0, 100.0}, 30.0, 20.0);
  const std::vector<Vec2> expected = {Vec2(20.0, 20.0), Vec2(80.0, 20.0), Vec2(80.0, 50.0),
                                      Vec2(20.0, 50.0), Vec2(20.0, 80.0), Vec2(80.0, 80.0)};
  EXPECT_EQ(w, expected);
}

TEST(Boustrophedon, StripOfATeam) {
  // Band 1 of 2 in a 100 x 100 region: y in [50, 100]; margin 10, spacing 20: x [10, 90],
  // lanes 60, 80, then 90.
  const Rect strip = coverage_strip({100.0, 100.0}, 1, 2);
  EXPECT_EQ(strip.x0, 0.0);
  EXPECT_EQ(strip.y0, 50.0);
  EXPECT_EQ(strip.x1, 100.0);
  EXPECT_EQ(strip.y1, 100.0);
  const std::vector<Vec2> w = boustrophedon(strip, 20.0, 10.0);
  const std::vector<Vec2> expected = {Vec2(10.0, 60.0), Vec2(90.0, 60.0), Vec2(90.0, 80.0),
                                      Vec2(10.0, 80.0), Vec2(10.0, 90.0), Vec2(90.0, 90.0)};
  EXPECT_EQ(w, expected);
}

TEST(Boustrophedon, RejectsNonPositiveSpacing) {
  EXPECT_THROW(boustrophedon({0.0, 0.0, 100.0, 100.0}, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(boustrophedon({0.0, 0.0, 100.0, 100.0}, -1.0, 20.0), std::invalid_argument);
}

TEST(CoveragePathFollower, GoesForwardsThenBackwards) {
  // A (0, 0), B (10, 0), C (10, 10), arrival radius 1.
  const Vec2 a(0.0, 0.0);
  const Vec2 b(10.0, 0.0);
  const Vec2 c(10.0, 10.0);
  CoveragePathFollower f({a, b, c}, 1.0);
  EXPECT_EQ(f.target(Vec2(5.0, 5.0)), a);  // not there yet: the first waypoint
  EXPECT_EQ(f.target(a), b);               // A reached: on to B
  EXPECT_EQ(f.target(Vec2(5.0, 0.0)), b);  // on the way
  EXPECT_EQ(f.target(Vec2(9.5, 0.2)), c);  // within 1 m of B
  EXPECT_EQ(f.target(c), b);               // the end: back the way it came
  EXPECT_EQ(f.next_index(), 1u);
  EXPECT_EQ(f.target(b), a);
  EXPECT_EQ(f.target(a), b);               // and forwards again
  EXPECT_EQ(f.next_index(), 1u);
}

TEST(CoveragePathFollower, SkipsSeveralWaypointsReachedAtOnce) {
  // A and B are 0.5 m apart: standing on A reaches both.
  CoveragePathFollower f({Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(10.0, 0.0)}, 1.0);
  EXPECT_EQ(f.target(Vec2(0.0, 0.0)), Vec2(10.0, 0.0));
  EXPECT_EQ(f.next_index(), 2u);
}

TEST(CoveragePathFollower, SingleWaypointAndEmptyPath) {
  CoveragePathFollower f({Vec2(3.0, 3.0)}, 1.0);
  EXPECT_EQ(f.target(Vec2(3.0, 3.0)), Vec2(3.0, 3.0));
  EXPECT_THROW(CoveragePathFollower({}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace uavcov
