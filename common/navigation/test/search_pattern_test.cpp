// The expanding-square search for a lost target.
#include "search_pattern.hpp"

#include "guidance.hpp"
#include "kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavcov {
namespace {

void expect_point(const Vec2& actual, double x, double y, double tol = 1e-9) {
  EXPECT_NEAR(actual.x(), x, tol);
  EXPECT_NEAR(actual.y(), y, tol);
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double distance_to_polyline(const Vec2& p, const std::vector<Vec2>& w) {
  double best = (p - w.front()).norm();
  for (std::size_t i = 1; i < w.size(); ++i) best = std::min(best, distance_to_segment(p, w[i - 1], w[i]));
  return best;
}

TEST(SearchPattern, SpacingIsTheSquareInscribedInTheFootprint) {
  EXPECT_DOUBLE_EQ(search_spacing(20.0), 20.0 * std::sqrt(2.0));
}

TEST(SearchPattern, AnIsotropicCovarianceGivesAnExpandingSquareFromThePrediction) {
  // GIVEN a footprint of R = 10 (s = 10 sqrt 2), the prediction in the middle of a large region
  //       and a round covariance (a0 = 0)
  // THEN the legs are E 1, N 1, W 2, S 2, E 3, ... spacings, starting on the prediction.
  const RegionSpec region{1000.0, 1000.0};
  const double s = 10.0 * std::sqrt(2.0);
  const SearchPattern p = expanding_search(Vec2(500.0, 500.0), 25.0 * Mat2::Identity(), 10.0, region);
  EXPECT_DOUBLE_EQ(p.spacing, s);
  EXPECT_EQ(p.seed_half_cells, 0);
  ASSERT_GE(p.waypoints.size(), 7u);
  expect_point(p.waypoints[0], 500.0, 500.0);
  expect_point(p.waypoints[1], 500.0 + s, 500.0);
  expect_point(p.waypoints[2], 500.0 + s, 500.0 + s);
  expect_point(p.waypoints[3], 500.0 - s, 500.0 + s);
  expect_point(p.waypoints[4], 500.0 - s, 500.0 - s);
  expect_point(p.waypoints[5], 500.0 + 2 * s, 500.0 - s);
  expect_point(p.waypoints[6], 500.0 + 2 * s, 500.0 + 2 * s);
}

TEST(SearchPattern, ExpandsRingByRingAndStaysInsideTheRegion) {
  const RegionSpec region{100.0, 80.0};
  const double R = 12.0;
  const SearchPattern p = expanding_search(Vec2(30.0, 25.0), 100.0 * Mat2::Identity(), R, region);
  const double half = R / std::sqrt(2.0);
  double previous_ring = 0.0;
  for (const Vec2& w : p.waypoints) {
    EXPECT_GE(w.x(), half - 1e-9);
    EXPECT_LE(w.x(), region.width - half + 1e-9);
    EXPECT_GE(w.y(), half - 1e-9);
    EXPECT_LE(w.y(), region.height - half + 1e-9);
  }
  // Before clamping changes anything, each corner lies on a ring no nearer than the last.
  for (std::size_t i = 1; i < 6; ++i) {
    const Vec2 d = p.waypoints[i] - Vec2(30.0, 25.0);
    const double ring = std::max(std::abs(d.x()), std::abs(d.y()));
    EXPECT_GE(ring + 1e-9, previous_ring);
    previous_ring = ring;
  }
}

TEST(SearchPattern, FlyingThePatternSeesTheWholeRegion) {
  // Wherever the target went, the camera passes over it: every point of the region is within
  // the footprint radius of the flown polyline.
  const RegionSpec region{100.0, 100.0};
  for (const double R : {20.0, 10.0}) {
  for (const Vec2& centre : {Vec2(50.0, 50.0), Vec2(5.0, 95.0), Vec2(80.0, 10.0)}) {
    for (const Mat2& cov : {Mat2(Mat2::Identity()), Mat2((Mat2() << 900.0, 0.0, 0.0, 25.0).finished()),
                            Mat2((Mat2() << 400.0, 350.0, 350.0, 400.0).finished())}) {
      const SearchPattern p = expanding_search(centre, cov, R, region);
      for (double x = 0.0; x <= 100.0; x += 2.5) {
        for (double y = 0.0; y <= 100.0; y += 2.5) {
          EXPECT_LE(distance_to_polyline(Vec2(x, y), p.waypoints), R + 1e-9)
              << "point (" << x << ", " << y << ") from centre " << centre.transpose()
              << " covariance " << cov(0, 0) << " " << cov(0, 1) << " " << cov(1, 1);
        }
      }
    }
  }
  }
}

TEST(SearchPattern, AnElongatedCovarianceStretchesTheFirstLegAlongItsMajorAxis) {
  // GIVEN sigma = 60 m along (1, 1)/sqrt 2 and 10 m across, R = 10 (s = 14.14 m)
  // THEN a0 = floor(2 (60 - 10) / 14.14) = floor(7.07) = 7 and the first leg runs along (1, 1).
  const RegionSpec region{1000.0, 1000.0};
  const Vec2 u = Vec2(1.0, 1.0).normalized();
  const Vec2 v(-u.y(), u.x());
  const Mat2 cov = 3600.0 * u * u.transpose() + 100.0 * v * v.transpose();
  // The UAV arrived heading along -u: the pattern goes on that way first, to -a0 u.
  const SearchPattern p = expanding_search(Vec2(500.0, 500.0), cov, 10.0, region, -u);
  EXPECT_EQ(p.seed_half_cells, 7);
  EXPECT_NEAR(p.major_axis.dot(u), 1.0, 1e-9);
  const double s = p.spacing;
  expect_point(p.waypoints[0], 500.0, 500.0);
  const Vec2 start = Vec2(500.0, 500.0) - 7 * s * u;
  expect_point(p.waypoints[1], start.x(), start.y());
  const Vec2 end = start + 15 * s * u;  // 2 a0 + 1 cells
  expect_point(p.waypoints[2], end.x(), end.y());
}

TEST(SearchPattern, ARoundSearchStartsStraightAheadOfTheUav) {
  // The UAV came flying south: the ground north of the prediction was just seen, so the first
  // leg goes on south, and the pattern still covers the region.
  const RegionSpec region{100.0, 100.0};
  const SearchPattern p = expanding_search(Vec2(50.0, 60.0), 4.0 * Mat2::Identity(), 10.0, region,
                                           Vec2(0.0, -2.0));
  EXPECT_EQ(p.seed_half_cells, 0);
  ASSERT_GE(p.waypoints.size(), 2u);
  expect_point(p.waypoints[1], 50.0, 60.0 - 10.0 * std::sqrt(2.0));
  for (double x = 0.0; x <= 100.0; x += 5.0) {
    for (double y = 0.0; y <= 100.0; y += 5.0) {
      EXPECT_LE(distance_to_polyline(Vec2(x, y), p.waypoints), 10.0 + 1e-9);
    }
  }
  // And an elongated one starts at the end of its stretched leg that lies ahead.
  const Mat2 along_x = (Mat2() << 900.0, 0.0, 0.0, 4.0).finished();
  const SearchPattern q = expanding_search(Vec2(50.0, 50.0), along_x, 10.0, region, Vec2(-1.0, 0.2));
  ASSERT_GE(q.seed_half_cells, 1);
  EXPECT_LT(q.waypoints[1].x(), 50.0);
}

TEST(SearchFollower, AdvancesThroughTheWaypointsAndFinishes) {
  SearchPattern p;
  p.waypoints = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0)};
  SearchFollower f(p, 0.5);
  expect_point(f.target(Vec2(0.1, 0.0)), 10.0, 0.0);
  expect_point(f.target(Vec2(5.0, 0.0)), 10.0, 0.0);
  expect_point(f.target(Vec2(9.8, 0.0)), 10.0, 10.0);
  EXPECT_FALSE(f.finished());
  f.target(Vec2(10.0, 9.9));
  EXPECT_TRUE(f.finished());
}

TEST(SearchFollower, PassesAWaypointInsideTheTurningCircleInsteadOfStandingBesideIt) {
  // GIVEN a UAV at the origin heading +x (Vmax 1 m/s, Umax 0.2 rad/s: turning radius 5 m) and
  //       a waypoint 3 m abeam, then one far ahead
  SearchPattern p;
  p.waypoints = {Vec2(0.0, 3.0), Vec2(60.0, 3.0)};
  const auto fly = [&](SearchFollower f) {
    UnicycleState uav{Vec2::Zero(), Vec2(1.0, 0.0)};
    for (int k = 0; k < 600; ++k) {  // 60 s
      const Vec2 aim = f.target(uav.position, uav.heading);
      const ControlInput c = sliding_mode_step(uav.heading, aim - uav.position, 1.0, 0.2, 0.1);
      uav = integrate(uav, constrain(c, uav.heading, 1.0, 0.2), 0.1);
    }
    return uav.position;
  };
  // THEN without the pass the guidance law reverses every tick and the UAV stays beside the
  //      first waypoint; with it the UAV goes on to the second.
  EXPECT_LT(fly(SearchFollower(p, 0.5)).norm(), 5.0);
  EXPECT_GT(fly(SearchFollower(p, 0.5, 5.0, 5.0)).x(), 30.0);
}

TEST(SearchFollower, PassesOnlyWithinThePassRadiusAndInsideTheTurningCircle) {
  SearchPattern p;
  p.waypoints = {Vec2(3.0, 0.0), Vec2(0.0, 3.0)};
  // Straight ahead at 3 m: flown to, not passed.
  SearchFollower ahead(p, 0.5, 5.0, 5.0);
  expect_point(ahead.target(Vec2::Zero(), Vec2(1.0, 0.0)), 3.0, 0.0);
  // Abeam at 3 m (inside the circle: 9 < 2 * 5 * 3): passed; the next is straight ahead.
  SearchFollower abeam(p, 0.5, 5.0, 5.0);
  expect_point(abeam.target(Vec2::Zero(), Vec2(0.0, 1.0)), 0.0, 3.0);
  // Abeam at 3 m but a pass radius of 2 m: kept.
  SearchFollower tight(p, 0.5, 5.0, 2.0);
  expect_point(tight.target(Vec2::Zero(), Vec2(0.0, 1.0)), 3.0, 0.0);
}

}  // namespace
}  // namespace uavcov
