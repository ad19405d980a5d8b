// The front search: where a lost target can be, the team's split of it, and a turned target.
#include "search_front.hpp"

#include "briefing.hpp"
#include "test_support.hpp"
#include "uav_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

namespace uavcov {
namespace {

constexpr double kCell = 1.0;

Vec2 at_angle(const Vec2& centre, double radius, double angle) {
  return centre + radius * Vec2(std::cos(angle), std::sin(angle));
}

TEST(ReachableSet, GrowsAsTheDiscTheTargetCanHaveReached) {
  // GIVEN a target seen at (50, 50) at t = 10 s, at most 0.5 m/s since
  // WHEN 20 s pass
  // THEN every point within 10 m is possible and none beyond 10 m and a cell and a half.
  ReachableSet set(RegionSpec{100.0, 100.0}, kCell);
  set.reset(Vec2(50.3, 49.8), 10.0, 0.5);
  EXPECT_EQ(set.size(), 1);
  set.grow_to(30.0);
  EXPECT_DOUBLE_EQ(set.front_radius(30.0), 10.0);
  for (int i = 0; i < 72; ++i) {
    const double a = i * 2.0 * kPi / 72.0;
    for (double r : {0.0, 3.0, 7.0, 9.99}) {
      EXPECT_TRUE(set.contains(at_angle(Vec2(50.3, 49.8), r, a))) << r << " m at " << a;
    }
    EXPECT_FALSE(set.contains(at_angle(Vec2(50.3, 49.8), 10.0 + 1.5 * kCell, a))) << a;
  }
  // About the disc's area, not the square's.
  EXPECT_NEAR(set.size(), kPi * 10.5 * 10.5, 0.15 * kPi * 100.0);
}

TEST(ReachableSet, ASeenHoleRefillsFromItsEdgeAtTheTargetsSpeed) {
  // GIVEN the disc of radius 10 m about (50, 50)
  // WHEN a footprint of 6 m over its centre sees nothing
  // THEN the centre is no longer possible, the rim still is; the hole refills from its edge at
  //      0.5 m/s: after 2 s (1 m) the centre is still empty, after 12 s (6 m) it is possible again.
  ReachableSet set(RegionSpec{100.0, 100.0}, kCell);
  set.reset(Vec2(50.0, 50.0), 0.0, 0.5);
  set.grow_to(20.0);
  const int whole = set.size();
  set.clear(Vec2(50.0, 50.0), 6.0);
  EXPECT_LT(set.size(), whole);
  EXPECT_FALSE(set.contains(Vec2(50.0, 50.0)));
  EXPECT_FALSE(set.contains(Vec2(53.0, 50.0)));
  EXPECT_TRUE(set.contains(Vec2(58.0, 50.0)));
  EXPECT_TRUE(set.contains(Vec2(50.0, 41.0)));
  set.grow_to(22.0);
  EXPECT_FALSE(set.contains(Vec2(50.0, 50.0)));
  EXPECT_TRUE(set.contains(Vec2(55.0, 50.0)));
  set.grow_to(32.0);
  EXPECT_TRUE(set.contains(Vec2(50.0, 50.0)));
  // The outer edge grew too: 16 m now.
  EXPECT_TRUE(set.contains(Vec2(65.5, 50.0)));
  EXPECT_FALSE(set.contains(Vec2(68.0, 50.0)));
}

TEST(ReachableSet, ClearsOnlyCellsWhollyInTheFootprintAndStaysInTheRegion) {
  ReachableSet set(RegionSpec{100.0, 50.0}, kCell);
  set.reset(Vec2(2.0, 2.0), 0.0, 1.0);
  set.grow_to(10.0);
  EXPECT_FALSE(set.contains(Vec2(-1.0, 2.0)));
  EXPECT_FALSE(set.contains(Vec2(2.0, -1.0)));
  EXPECT_TRUE(set.contains(Vec2(0.1, 0.1)));
  EXPECT_TRUE(set.contains(Vec2(11.0, 2.0)));
  // The cell (5, 1) has its centre (5.5, 1.5) 1.5 m from (4, 1.5): inside a 2 m footprint, but
  // not wholly (its far corner is 2.12 m away), so it stays possible.
  set.clear(Vec2(4.0, 1.5), 2.0);
  EXPECT_TRUE(set.contains(Vec2(5.5, 1.5)));
  EXPECT_FALSE(set.contains(Vec2(4.5, 1.5)));
}

TEST(ReachableSet, ASetSeenEmptyIsRefilledWithALargerBound) {
  // GIVEN a set cleared whole: the target was faster than the bound
  // THEN refill makes the whole disc of the raised bound possible, nothing seen counted.
  ReachableSet set(RegionSpec{100.0, 100.0}, kCell);
  set.reset(Vec2(50.0, 50.0), 0.0, 0.5);
  set.grow_to(10.0);
  set.clear(Vec2(50.0, 50.0), 20.0);
  EXPECT_TRUE(set.empty());
  set.refill(10.0, 1.0);
  EXPECT_DOUBLE_EQ(set.speed(), 1.0);
  EXPECT_TRUE(set.contains(Vec2(50.0, 50.0)));
  EXPECT_TRUE(set.contains(Vec2(59.5, 50.0)));
  EXPECT_FALSE(set.contains(Vec2(62.0, 50.0)));
  set.grow_to(20.0);
  EXPECT_TRUE(set.contains(Vec2(69.5, 50.0)));
}

TEST(FrontSearch, EachPointGoesToTheNearestOfTheParty) {
  const std::vector<FrontSearcher> party = {{2, {80.0, 50.0}}, {1, {20.0, 50.0}}};
  EXPECT_EQ(front_share(Vec2(30.0, 90.0), party), 1u);
  EXPECT_EQ(front_share(Vec2(70.0, 10.0), party), 2u);
  // A tie goes to the smaller id, whatever the order.
  EXPECT_EQ(front_share(Vec2(50.0, 0.0), party), 1u);
  EXPECT_EQ(front_share(Vec2(50.0, 0.0), {party[1], party[0]}), 1u);
  EXPECT_EQ(front_share(Vec2(50.0, 0.0), {}), 0u);
}

// The ring a square centred on p has not reached: the disc of 30 m about (50, 50) seen empty
// within 20 m of its centre.
ReachableSet ring() {
  ReachableSet set(RegionSpec{100.0, 100.0}, kCell);
  set.reset(Vec2(50.0, 50.0), 0.0, 0.5);
  set.grow_to(60.0);
  set.clear(Vec2(50.0, 50.0), 20.0);
  return set;
}

TEST(FrontSearch, ASearcherAtTheCentreGoesToTheFront) {
  const ReachableSet set = ring();
  const std::optional<Vec2> goal = front_goal(set, 1, {{1, {50.0, 50.0}}}, 14.0);
  ASSERT_TRUE(goal.has_value());
  EXPECT_GT((*goal - Vec2(50.0, 50.0)).norm(), 18.0);
  EXPECT_LT((*goal - Vec2(50.0, 50.0)).norm(), 32.0);
}

TEST(FrontSearch, TwoSearchersTakeOppositeSidesOfTheFront) {
  const ReachableSet set = ring();
  const std::vector<FrontSearcher> party = {{1, {45.0, 50.0}}, {2, {55.0, 50.0}}};
  const std::optional<Vec2> first = front_goal(set, 1, party, 14.0);
  const std::optional<Vec2> second = front_goal(set, 2, party, 14.0);
  ASSERT_TRUE(first.has_value());
  ASSERT_TRUE(second.has_value());
  EXPECT_LT(first->x(), 50.0);
  EXPECT_GT(second->x(), 50.0);
  EXPECT_EQ(front_share(*first, party), 1u);
  EXPECT_EQ(front_share(*second, party), 2u);
  // Not of the party, or nothing left in its share: no goal.
  EXPECT_FALSE(front_goal(set, 3, party, 14.0).has_value());
  EXPECT_FALSE(front_goal(set, 1, {{1, {-500.0, 50.0}}, {2, {50.0, 50.0}}}, 14.0).has_value());
}

// The likely search's samples: a target seen at (50, 50) going east at 0.2 m/s, epsilon 0.1.
SearchParticles seen_going_east(SearchParticles::Motion motion = {}) {
  SearchParticles particles(RegionSpec{100.0, 100.0}, 500, motion);
  particles.reset(Vec2(50.0, 50.0), Vec2(0.2, 0.0), 0.1, 10.0, 7);
  return particles;
}

double share_within(const SearchParticles& particles, const Vec2& centre, double radius) {
  int inside = 0;
  for (const SearchParticles::Sample& s : particles.samples())
    inside += (s.position - centre).norm() <= radius;
  return static_cast<double>(inside) / particles.count();
}

TEST(SearchParticles, StraightMoversOnTheFrontWanderersNearTheSighting) {
  // GIVEN the target above, unseen for 30 s
  // THEN no sample beyond what its motion reaches: a straight mover (|v| + epsilon) 30 s = 9 m,
  //      a wanderer twice that; some weight is at the straight prediction (56, 50) and some
  //      stays near the sighting, which the front's uniform weight does not tell apart.
  SearchParticles particles = seen_going_east();
  EXPECT_EQ(particles.count(), 500);
  particles.advance_to(40.0);
  for (const SearchParticles::Sample& s : particles.samples()) {
    const double from = (s.position - Vec2(50.0, 50.0)).norm();
    EXPECT_LE(from, (s.leg_left < 0.0 ? 1.0 : 2.0) * 0.3 * 30.0 + 1e-9);
  }
  EXPECT_GT(share_within(particles, Vec2(56.0, 50.0), 2.0), 0.15);
  EXPECT_GT(share_within(particles, Vec2(50.0, 50.0), 4.0), 0.1);
}

TEST(SearchParticles, WanderersWalkBackIntoGroundSeenEmpty) {
  // GIVEN the target above, 20 s unseen, and a footprint of 6 m over the sighting seeing nothing
  // THEN no sample is left inside it, there are as many as before (drawn again from the rest),
  //      and 40 s later wanderers have walked back into it; without wandering and turning
  //      (every sample straight on) none does.
  for (const bool wander : {true, false}) {
    SearchParticles::Motion motion;
    if (!wander) motion.wander_diffusion = 0.0, motion.straight_turn_rate = 0.0;
    SearchParticles particles = seen_going_east(motion);
    particles.advance_to(30.0);
    particles.clear(Vec2(50.0, 50.0), 6.0);
    EXPECT_EQ(share_within(particles, Vec2(50.0, 50.0), 6.0), 0.0);
    EXPECT_EQ(particles.count(), 500);
    EXPECT_EQ(particles.restarts(), 0);
    particles.advance_to(70.0);
    if (wander) {
      EXPECT_GT(share_within(particles, Vec2(50.0, 50.0), 6.0), 0.01);
    } else {
      // Straight on from the sighting, each sample only moves away from it.
      EXPECT_EQ(share_within(particles, Vec2(50.0, 50.0), 6.0), 0.0);
    }
  }
}

TEST(SearchParticles, ASetSeenEmptyStartsAgainFromTheSightingFaster) {
  // GIVEN the target above, 30 s unseen: every sample within 18 m
  // WHEN a footprint of 19 m over the sighting sees nothing
  // THEN the samples are drawn afresh, half as fast again each time until some are outside it,
  //      and moved to now: all outside it, within the raised bound.
  SearchParticles particles = seen_going_east();
  particles.advance_to(40.0);
  particles.clear(Vec2(50.0, 50.0), 19.0);
  ASSERT_GE(particles.restarts(), 1);
  EXPECT_EQ(particles.count(), 500);
  EXPECT_EQ(share_within(particles, Vec2(50.0, 50.0), 19.0), 0.0);
  EXPECT_EQ(share_within(particles, Vec2(50.0, 50.0),
                         std::pow(1.5, particles.restarts()) * 18.0 + 1e-9),
            1.0);
  // A footprint over the whole region: nothing is left, however fast.
  particles.clear(Vec2(50.0, 50.0), 200.0);
  EXPECT_EQ(particles.count(), 0);
}

TEST(SearchParticles, TheSameSightingAndFootprintsGiveTheSameSamples) {
  // Teammates keep the same samples without a message: a function of the seed and the footprints.
  SearchParticles a = seen_going_east();
  SearchParticles b = seen_going_east();
  for (SearchParticles* p : {&a, &b}) {
    p->advance_to(25.0);
    p->clear(Vec2(52.0, 50.0), 4.0);
    p->advance_to(40.0);
  }
  ASSERT_EQ(a.count(), b.count());
  for (int i = 0; i < a.count(); ++i) {
    EXPECT_EQ(a.samples()[static_cast<std::size_t>(i)].position,
              b.samples()[static_cast<std::size_t>(i)].position);
  }
  SearchParticles other(RegionSpec{100.0, 100.0}, 500);
  other.reset(Vec2(50.0, 50.0), Vec2(0.2, 0.0), 0.1, 10.0, 8);
  other.advance_to(40.0);
  EXPECT_NE(other.samples()[1].position, a.samples()[1].position);
}

TEST(LikelySearch, SteersToTheSamplesOfItsShare) {
  // GIVEN every sample straight on at exactly 0.2 m/s east: at (56, 50) after 30 s
  // THEN a lone searcher steers there; of two, the one nearer takes it, the other has nothing.
  SearchParticles::Motion motion;
  motion.straight_turn_rate = 0.0, motion.wander_diffusion = 0.0;
  motion.wander_slowest = motion.wander_fastest = 1.0;
  SearchParticles particles(RegionSpec{100.0, 100.0}, 50, motion);
  particles.reset(Vec2(50.0, 50.0), Vec2(0.2, 0.0), 0.0, 10.0, 3);
  particles.advance_to(40.0);
  const RegionSpec region{100.0, 100.0};
  const std::optional<Vec2> alone = likely_goal(particles, region, 1, {{1, {10.0, 10.0}}}, 14.0);
  ASSERT_TRUE(alone.has_value());
  EXPECT_NEAR((*alone - Vec2(56.0, 50.0)).norm(), 0.0, 1e-6);
  const std::vector<FrontSearcher> party = {{1, {20.0, 50.0}}, {2, {90.0, 50.0}}};
  EXPECT_FALSE(likely_goal(particles, region, 1, party, 14.0).has_value());
  ASSERT_TRUE(likely_goal(particles, region, 2, party, 14.0).has_value());
  EXPECT_FALSE(likely_goal(particles, region, 3, party, 14.0).has_value());
}

// A target briefed at (60, 50) going east at 0.28 m/s that turns north at (65.6, 50), 20 s in,
// while a single UAV (R = 10 m) is on its way from (10, 10): when the UAV comes to the
// prediction, the target is 18 m off it and heading away. Returns when the UAV saw it again after
// declaring it lost (or nothing within the 500 s).
struct TurnedTarget {
  std::optional<double> lost;
  std::optional<double> found;
};

TurnedTarget search_for_target(SearchMode mode, const std::function<Vec2(double)>& truth) {
  Scenario s = test::paper_scenario(Algorithm::single_uav, 500.0);
  s.camera.altitude = 10.0;
  s.estimation.paths_known = false;
  s.estimation.search = mode;
  s.uavs.push_back(test::uav_at(1, Vec2(10.0, 10.0), -kPi / 2.0));
  TargetSpec t;
  t.id = 1;
  t.path.kind = PathKind::polyline;
  t.path.points = {Vec2(60.0, 50.0), Vec2(65.6, 50.0), Vec2(65.6, 95.0)};
  t.speed = 0.28;
  t.phase = 0.0;
  t.speed_variation = 0.0;
  s.targets.push_back(t);
  const Mission mission = make_mission(s);
  UavAgent agent(mission, 1);
  std::vector<UavState> team{agent.initial_state()};
  TurnedTarget out;
  for (Tick k = 0; k < 5000; ++k) {
    const double time = s.time_of(k);
    CameraFrame frame{1, k, time, {}, 0};
    const Vec2 target = truth(time);
    // The camera of flat ground: R = Z tan(alpha / 2) = 10 m.
    if ((target - agent.state().position).norm() <= 10.0) {
      frame.seen.push_back({1, time, target, Vec2::Zero()});
      if (out.lost) {
        out.found = time;
        return out;
      }
    }
    team = {agent.step(frame, team)};
    if (!out.lost && team[0].mode == UavMode::searching) out.lost = time;
  }
  return out;
}

TurnedTarget search_for_turned_target(SearchMode mode) {
  return search_for_target(mode, [](double time) {
    const double along = 0.28 * time;
    if (along <= 5.6) return Vec2(60.0 + along, 50.0);
    return Vec2(65.6, std::min(95.0, 50.0 + along - 5.6));
  });
}

// The same target, but it turns back at (65.6, 50) and wanders to a stop near where it was
// briefed, (58, 60), off the UAV's way to the prediction: a walker, not a straight mover.
TurnedTarget search_for_target_that_came_back(SearchMode mode) {
  return search_for_target(mode, [](double time) {
    const double along = 0.28 * time;
    if (along <= 5.6) return Vec2(60.0 + along, 50.0);
    const Vec2 turn(65.6, 50.0), rest(58.0, 60.0);
    const double back = std::min(1.0, 0.15 * (time - 20.0) / (rest - turn).norm());
    return Vec2(turn + back * (rest - turn));
  });
}

TEST(LikelySearch, FindsATargetThatCameBackWhereTheFrontDoesNot) {
  const TurnedTarget front = search_for_target_that_came_back(SearchMode::front);
  const TurnedTarget likely = search_for_target_that_came_back(SearchMode::likely);
  ASSERT_TRUE(front.lost.has_value());
  ASSERT_TRUE(likely.lost.has_value());
  EXPECT_NEAR(*front.lost, *likely.lost, 0.05);  // the same pursuit until the loss
  ASSERT_TRUE(likely.found.has_value());
  // The front sweeps its rim first; the likely search looks near the sighting early (12.2 s
  // against 23.8 s when written).
  EXPECT_TRUE(!front.found.has_value() ||
              *likely.found - *likely.lost < *front.found - *front.lost - 10.0)
      << "likely " << *likely.found - *likely.lost << " s, front " << *front.found - *front.lost;
}

TEST(LikelySearch, FindsATargetThatTurnedAsTheFrontDoes) {
  const TurnedTarget likely = search_for_turned_target(SearchMode::likely);
  ASSERT_TRUE(likely.lost.has_value());
  ASSERT_TRUE(likely.found.has_value());
  EXPECT_LT(*likely.found - *likely.lost, 120.0);  // 36.8 s when written
}

TEST(FrontSearch, FindsATargetThatTurnedWhereTheExpandingSquareDoesNot) {
  const TurnedTarget square = search_for_turned_target(SearchMode::alone);
  const TurnedTarget front = search_for_turned_target(SearchMode::front);
  ASSERT_TRUE(square.lost.has_value());
  ASSERT_TRUE(front.lost.has_value());
  EXPECT_NEAR(*square.lost, *front.lost, 0.05);  // the same pursuit until the loss
  ASSERT_TRUE(front.found.has_value());
  EXPECT_LT(*front.found - *front.lost, 120.0);
  EXPECT_TRUE(!square.found.has_value() || *square.found - *square.lost > 120.0)
      << "square found it after " << *square.found - *square.lost << " s";
}

}  // namespace
}  // namespace uavcov
