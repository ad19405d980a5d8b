// Ground truth of a target's motion: about constant speed along its path.
#include "target_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// ---- targets off fixed paths (issue 9) --------------------------------------------------------

namespace uavcov {
namespace {

Scenario walk_scenario(std::uint64_t seed) {
  Scenario s;
  s.duration = 500.0;
  s.seed = seed;
  s.region = {100.0, 60.0};
  TargetSpec t;
  t.id = 3;
  t.motion.kind = MotionKind::random_walk;
  t.motion.start = Vec2(50.0, 30.0);
  t.motion.speed_max = 0.4;
  t.motion.turn_sigma = 0.6;
  t.motion.leg_time = 4.0;
  s.targets.push_back(t);
  return s;
}

TEST(RandomWalkMotion, SpeedIsBoundedAndTheTargetStaysInTheRegion) {
  const Scenario s = walk_scenario(5);
  const TargetMotion m(s.targets[0], s);
  double slowest = 1e9;
  Vec2 previous = m.position(0.0);
  EXPECT_NEAR((previous - Vec2(50.0, 30.0)).norm(), 0.0, 1e-12);
  for (int k = 1; k <= 5000; ++k) {
    const double t = 0.1 * k;
    const Vec2 p = m.position(t);
    const double v = m.velocity(t).norm();
    EXPECT_LE(v, 0.4 + 1e-12);
    EXPECT_GE(v, 0.2 - 1e-12);  // speed_max / 2
    slowest = std::min(slowest, v);
    EXPECT_GE(p.x(), 0.0);
    EXPECT_LE(p.x(), 100.0);
    EXPECT_GE(p.y(), 0.0);
    EXPECT_LE(p.y(), 60.0);
    // Displacement over a tick never exceeds what the speed bound allows (reflections included).
    EXPECT_LE((p - previous).norm(), 0.4 * 0.1 + 1e-9);
    previous = p;
  }
}

TEST(RandomWalkMotion, TurnsAndIsDeterminedByTheSeed) {
  const Scenario s5 = walk_scenario(5);
  const Scenario s6 = walk_scenario(6);
  const TargetMotion a(s5.targets[0], s5);
  const TargetMotion b(s5.targets[0], s5);
  const TargetMotion c(s6.targets[0], s6);
  bool differs = false;
  double largest_turn = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.5 * k;
    EXPECT_EQ(a.position(t), b.position(t));
    EXPECT_EQ(a.velocity(t), b.velocity(t));
    differs = differs || (a.position(t) - c.position(t)).norm() > 1.0;
    const Vec2 v0 = a.velocity(t);
    const Vec2 v1 = a.velocity(t + 4.0);
    largest_turn = std::max(largest_turn, std::abs(std::atan2(cross(v0, v1), v0.dot(v1))));
  }
  EXPECT_TRUE(differs);
  EXPECT_GT(largest_turn, 0.3);  // it does turn, not only reflect
}

Scenario road_scenario(std::uint64_t seed) {
  Scenario s;
  s.duration = 500.0;
  s.seed = seed;
  s.roads.nodes = {Vec2(10, 10), Vec2(50, 10), Vec2(90, 10), Vec2(10, 50), Vec2(50, 50),
                   Vec2(90, 50)};
  s.roads.edges = {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {0, 3}, {1, 4}, {2, 5}};
  TargetSpec t;
  t.id = 2;
  t.speed = 0.5;
  t.speed_variation = 0.1;
  t.motion.kind = MotionKind::roads;
  t.motion.start_node = 4;
  s.targets.push_back(t);
  return s;
}

double distance_to_road(const Scenario& s, const Vec2& p) {
  double best = 1e9;
  for (const auto& [i, j] : s.roads.edges) {
    const Vec2 a = s.roads.nodes[static_cast<std::size_t>(i)];
    const Vec2 d = s.roads.nodes[static_cast<std::size_t>(j)] - a;
    const double u = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + u * d - p).norm());
  }
  return best;
}

TEST(RoadMotion, StaysOnTheEdgesAndTurnsAtRandomAtTheNodes) {
  const Scenario s = road_scenario(3);
  const TargetMotion m(s.targets[0], s);
  EXPECT_EQ(m.position(0.0), Vec2(50.0, 50.0));
  std::vector<int> visited(s.roads.nodes.size(), 0);
  for (int k = 0; k <= 5000; ++k) {
    const double t = 0.1 * k;
    const Vec2 p = m.position(t);
    EXPECT_LT(distance_to_road(s, p), 1e-9) << "t = " << t;
    EXPECT_GT(m.velocity(t).norm(), 0.0);
    for (std::size_t n = 0; n < s.roads.nodes.size(); ++n) {
      if ((p - s.roads.nodes[n]).norm() < 0.06) visited[n] = 1;
    }
  }
  // 250 m of road (over 6 edges of 40 m) through junctions: it passes several, not one road
  // back and forth.
  EXPECT_GE(std::count(visited.begin(), visited.end(), 1), 4);
  // The route is drawn long enough for the fastest speed the fluctuation allows.
  EXPECT_GT(m.path().length(), 0.5 * 1.1 * 500.0);
}

TEST(RoadMotion, TheRouteIsDeterminedByTheSeed) {
  const Scenario a = road_scenario(3);
  const Scenario b = road_scenario(4);
  const TargetMotion m1(a.targets[0], a);
  const TargetMotion m2(a.targets[0], a);
  const TargetMotion m3(b.targets[0], b);
  bool differs = false;
  for (int k = 0; k <= 500; ++k) {
    EXPECT_EQ(m1.position(k * 1.0), m2.position(k * 1.0));
    differs = differs || (m1.position(k * 1.0) - m3.position(k * 1.0)).norm() > 1.0;
  }
  EXPECT_TRUE(differs);
}

TEST(TargetMotion, ThePathKindIsTheSameWithEitherConstructor) {
  // The world builds every motion from the scenario; for a path it must be the paper's motion.
  Scenario s;
  s.seed = 7;
  s.targets.push_back(square_target(0.2));
  const TargetMotion a(s.targets[0], 7);
  const TargetMotion b(s.targets[0], s);
  for (int k = 0; k <= 200; ++k) {
    EXPECT_EQ(a.position(0.37 * k), b.position(0.37 * k));
    EXPECT_EQ(a.velocity(0.37 * k), b.velocity(0.37 * k));
  }
}

}  // namespace
}  // namespace uavcov

// ---- state(t): position and velocity in one call (issue 19) ----------------------------------

namespace uavcov {
namespace {

// Every motion kind, each with speed fluctuation, so that the arc, the fold, the segment search
// and the reflections all take part.
std::vector<TargetMotion> one_of_each_kind() {
  std::vector<TargetMotion> motions;
  TargetSpec polyline;
  polyline.id = 1;
  polyline.path.kind = PathKind::polyline;
  polyline.path.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 7.0)};
  polyline.speed = 0.4;
  polyline.speed_variation = 0.2;
  motions.emplace_back(polyline, 3);  // stops at t of about 42 s, inside the times below
  TargetSpec back_and_forth = polyline;
  back_and_forth.path.kind = PathKind::back_and_forth;
  motions.emplace_back(back_and_forth, 3);
  motions.emplace_back(square_target(0.2), 3);  // loop
  TargetSpec circle;
  circle.id = 4;
  circle.path.kind = PathKind::circle;
  circle.path.center = Vec2(20.0, 20.0);
  circle.path.radius = 6.0;
  circle.path.clockwise = true;
  circle.speed = 0.3;
  circle.speed_variation = 0.2;
  motions.emplace_back(circle, 3);
  const Scenario walk = walk_scenario(5);
  motions.emplace_back(walk.targets[0], walk);
  const Scenario roads = road_scenario(3);
  motions.emplace_back(roads.targets[0], roads);
  return motions;
}

TEST(TargetMotion, StateIsPositionAndVelocityBitForBit) {
  // GIVEN one motion of every kind
  // WHEN state(t) is asked at every tick of 500 s and at odd times between
  // THEN it is exactly position(t) and velocity(t): the world's truth may use either.
  for (const TargetMotion& m : one_of_each_kind()) {
    for (int k = 0; k <= 5000; ++k) {
      for (const double t : {0.1 * k, 0.1 * k + 0.0371}) {
        const TargetMotion::State x = m.state(t);
        ASSERT_EQ(x.position, m.position(t)) << "target " << m.id() << ", t = " << t;
        ASSERT_EQ(x.velocity, m.velocity(t)) << "target " << m.id() << ", t = " << t;
      }
    }
  }
}

TEST(TargetPath, PoseIsPositionAndDirectionBitForBit) {
  // Vertices and their neighbourhoods included: the segment search must pick the same segment.
  for (const TargetMotion& m : one_of_each_kind()) {
    if (m.kind() == MotionKind::random_walk) continue;
    const TargetPath& path = m.path();
    for (int i = -50; i <= 4000; ++i) {
      const double s = 0.05 * i;
      const TargetPath::Pose pose = path.pose(s);
      ASSERT_EQ(pose.position, path.position(s)) << "target " << m.id() << ", s = " << s;
      ASSERT_EQ(pose.direction, path.direction(s)) << "target " << m.id() << ", s = " << s;
    }
  }
}

}  // namespace
}  // namespace uavcov
