// The mission briefing: what every UAV is told about the targets at t = 0.
#include "briefing.hpp"

#include "target_motion.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace uavcov {
namespace {

// Two targets on straight roads at 0.2 m/s nominal, with a seeded fluctuation of the speed.
Scenario two_movers(InitialBelief initial, std::uint64_t seed) {
  Scenario s = test::paper_scenario(Algorithm::voronoi);
  s.seed = seed;
  s.estimation.initial = initial;
  s.estimation.speed_error = 0.1;
  s.estimation.position_error = 0.5;
  s.uavs = {test::uav_at(1, Vec2(50.0, 50.0))};
  for (TargetId id : {1, 2}) {
    TargetSpec t;
    t.id = id;
    t.path.kind = PathKind::polyline;
    t.path.points = {Vec2(10.0, 10.0 * id), Vec2(90.0, 10.0 * id)};
    t.speed = 0.2;
    t.speed_variation = 0.1;
    s.targets.push_back(t);
  }
  return s;
}

TEST(Briefing, ExactIsTheTruePositionAndTheNominalVelocity) {
  // GIVEN targets at (10, 10) and (10, 20) heading +x at 0.2 m/s nominal
  // THEN the exact briefing says so, with no error (the truth's speed fluctuates, the briefing
  //      does not).
  const Mission m = make_mission(two_movers(InitialBelief::exact, 3));
  ASSERT_EQ(m.priors.size(), 2u);
  EXPECT_EQ(m.priors[0].position, Vec2(10.0, 10.0));
  EXPECT_EQ(m.priors[1].position, Vec2(10.0, 20.0));
  EXPECT_NEAR((m.priors[0].velocity - Vec2(0.2, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.priors[1].velocity - Vec2(0.2, 0.0)).norm(), 0.0, 1e-12);
}

TEST(Briefing, MeasuredIsTheTruthWithTheCamerasErrors) {
  // GIVEN position_error 0.5 m and epsilon 0.1 m/s
  // WHEN briefed as measured
  // THEN each prior is within 0.5 m of the true position and within 0.1 m/s of the true
  //      velocity at t = 0 (not the nominal one), off by something; the same seed gives the same
  //      briefing (every UAV hears the same), another seed another one.
  const Scenario s = two_movers(InitialBelief::measured, 3);
  const Mission m = make_mission(s);
  ASSERT_EQ(m.priors.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j) {
    const TargetMotion truth(s.targets[j], s);
    const double position_off = (m.priors[j].position - truth.position(0.0)).norm();
    const double velocity_off = (m.priors[j].velocity - truth.velocity(0.0)).norm();
    EXPECT_LE(position_off, 0.5);
    EXPECT_LE(velocity_off, 0.1);
    EXPECT_GT(position_off, 0.0);
    EXPECT_GT(velocity_off, 0.0);
  }
  const Mission again = make_mission(s);
  EXPECT_EQ(again.priors[0].position, m.priors[0].position);
  EXPECT_EQ(again.priors[1].velocity, m.priors[1].velocity);
  const Mission other = make_mission(two_movers(InitialBelief::measured, 4));
  EXPECT_NE(other.priors[0].velocity, m.priors[0].velocity);
  // The two targets' errors are drawn apart.
  EXPECT_NE(m.priors[0].velocity - TargetMotion(s.targets[0], s).velocity(0.0),
            m.priors[1].velocity - TargetMotion(s.targets[1], s).velocity(0.0));
}

TEST(Briefing, MeasuredWithoutErrorsIsTheTrueState) {
  Scenario s = two_movers(InitialBelief::measured, 3);
  s.estimation.speed_error = 0.0;
  s.estimation.position_error = 0.0;
  const Mission m = make_mission(s);
  const TargetMotion truth(s.targets[0], s);
  EXPECT_EQ(m.priors[0].position, truth.position(0.0));
  EXPECT_EQ(m.priors[0].velocity, truth.velocity(0.0));
}

}  // namespace
}  // namespace uavcov
