// One UAV's decision loop (Algorithms 1-3), driven with scenarios built in code.
#include "uav_agent.hpp"

#include "briefing.hpp"
#include "pursuit_selection.hpp"
#include "test_support.hpp"
#include "uncertainty.hpp"
#include "world_sim.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov {
namespace {

using test::stationary_target;
using test::uav_at;

bool frame_sees(const CameraFrame& f, TargetId id) {
  for (const Observation& o : f.seen) {
    if (o.target == id) return true;
  }
  return false;
}

// The world's frame of tick k for one UAV at its current position.
CameraFrame frame_for(const WorldSim& world, Tick k, const UavAgent& agent) {
  const std::vector<TargetTruth> truth = world.truth(k);
  const std::vector<UavPosition> positions = {{agent.id(), agent.state().position}};
  const TickCoverage c = compute_coverage(world.scenario().camera, world.terrain(), truth, positions);
  return world.camera_frames(k, truth, positions, c)[0];
}

UavState teammate_state(UavId id, Tick tick, const Vec2& where, TargetId pursuit,
                        double pursuit_since, std::vector<Observation> observed = {}) {
  UavState s;
  s.uav = id;
  s.tick = tick;
  s.time = 0.1 * static_cast<double>(tick);
  s.position = where;
  s.pursuit = pursuit;
  s.pursuit_since = pursuit_since;
  s.mode = UavMode::pursuing;
  s.observed = std::move(observed);
  return s;
}

CameraFrame empty_frame(UavId uav, Tick k) {
  CameraFrame f;
  f.uav = uav;
  f.tick = k;
  f.time = 0.1 * static_cast<double>(k);
  return f;
}

TEST(UavAgent, InitialStateIsTheRosterPose) {
  Scenario s = test::paper_scenario(Algorithm::voronoi);
  s.uavs = {uav_at(1, Vec2(10.0, 20.0), kPi / 2.0)};
  s.targets = {stationary_target(1, Vec2(50.0, 50.0))};
  const UavAgent agent(make_mission(s), 1);
  const UavState st = agent.initial_state();
  EXPECT_EQ(st.uav, 1);
  EXPECT_EQ(st.tick, 0);
  EXPECT_EQ(st.position, Vec2(10.0, 20.0));
  EXPECT_NEAR(st.heading.x(), 0.0, 1e-15);
  EXPECT_NEAR(st.heading.y(), 1.0, 1e-15);
  EXPECT_EQ(st.pursuit, kNoTarget);
  EXPECT_THROW(UavAgent(make_mission(s), 7), std::invalid_argument);
}

TEST(UavAgent, Algorithm1KeepsItsPursuitTargetUntilSurveyedThenSwitches) {
  // GIVEN a UAV that cannot move (Vmax = Umax = 0) at the origin, T = 0, and
  //   target 1 on a clockwise circle, centre (45, 0), r = 26, 1 m/s, starting at angle pi/2:
  //            (45, 26), 51.97 m away; it first swings out to 71 m, then comes round to
  //            (19, 0). It enters the 20 m footprint when 2701 + 2340 cos(theta) <= 400, i.e. at
  //            theta = -(pi - 0.1829): after (pi/2 + 2.9587) * 26 = 117.8 s.
  //   target 2 parked at (0, -55).
  // WHEN it runs Algorithm 1 with the world's camera
  // THEN at t = 0 every beta is 0 and the nearest, target 1, becomes the PT; it is kept while a
  //      fresh selection would prefer target 2 (t = 60: target 1 at (64.3, -17.5), 66.6 m:
  //      gamma_1 = 60/66.6 = 0.90 < gamma_2 = 60/55 = 1.09); the tick target 1 is seen the PT
  //      switches to target 2.
  Scenario s = test::paper_scenario(Algorithm::single_uav, 150.0);
  s.uncertainty.hold = 0.0;
  s.uavs = {uav_at(1, Vec2::Zero())};
  TargetSpec circling;
  circling.id = 1;
  circling.path.kind = PathKind::circle;
  circling.path.center = Vec2(45.0, 0.0);
  circling.path.radius = 26.0;
  circling.path.clockwise = true;
  circling.speed = 1.0;
  circling.phase = 0.75;  // clockwise angle -0.75 * 2 pi = pi/2 (mod 2 pi)
  circling.speed_variation = 0.0;
  s.targets = {circling, stationary_target(2, Vec2(0.0, -55.0))};
  const WorldSim world(s, std::make_shared<FlatTerrain>());
  AgentOptions frozen;
  frozen.vmax = 0.0;
  frozen.umax = 0.0;
  UavAgent agent(make_mission(s), 1, frozen);

  Tick seen_at = -1;
  bool checked_fresh_choice = false;
  for (Tick k = 0; k < 1500 && seen_at < 0; ++k) {
    const CameraFrame frame = frame_for(world, k, agent);
    const UavState st = agent.step(frame, {});
    if (frame_sees(frame, 1)) {
      seen_at = k;
      EXPECT_EQ(st.pursuit, 2) << "tick " << k;
      EXPECT_EQ(agent.belief().last_seen_at(0), frame.time);
      break;
    }
    ASSERT_EQ(st.pursuit, 1) << "tick " << k;
    ASSERT_EQ(st.mode, UavMode::pursuing);
    if (k == 600) {
      // What Algorithm 1 would pick afresh now, from the same belief.
      SelectionProblem p;
      p.self = 1;
      p.uavs = {{1, Vec2::Zero(), kNoTarget}};
      for (std::size_t j = 0; j < 2; ++j) {
        p.targets.push_back({agent.belief().id_at(j), agent.belief().predict_at(j, 60.0),
                             beta(s.uncertainty, 60.0 - agent.belief().last_seen_at(j)), true});
      }
      EXPECT_NEAR((p.targets[0].position - Vec2(64.26, -17.47)).norm(), 0.0, 0.05);
      EXPECT_EQ(select_largest_gamma(p), 2);
      checked_fresh_choice = true;
    }
  }
  EXPECT_TRUE(checked_fresh_choice);
  ASSERT_GE(seen_at, 0);
  EXPECT_GE(seen_at, 1170);
  EXPECT_LE(seen_at, 1185);
  // The new PT is kept while target 1 stays in view.
  for (Tick k = seen_at + 1; k < seen_at + 20; ++k) {
    EXPECT_EQ(agent.step(frame_for(world, k, agent), {}).pursuit, 2);
  }
}

TEST(UavAgent, EveryTargetInViewIsSurveyedNotOnlyThePursuitTarget) {
  // UAV 1 at the origin; targets 2 (5, 0) and 3 (0, -8) under its camera, target 1 (50, 0) far.
  // The PT is target 1 (the others are in view), yet every tick's belief records targets 2
  // and 3 as just seen by UAV 1.
  Scenario s = test::paper_scenario(Algorithm::single_uav);
  s.uavs = {uav_at(1, Vec2::Zero())};
  s.targets = {stationary_target(1, Vec2(50.0, 0.0)), stationary_target(2, Vec2(5.0, 0.0)),
               stationary_target(3, Vec2(0.0, -8.0))};
  const WorldSim world(s, std::make_shared<FlatTerrain>());
  UavAgent agent(make_mission(s), 1);
  for (Tick k = 0; k <= 10; ++k) {
    const CameraFrame frame = frame_for(world, k, agent);
    ASSERT_TRUE(frame_sees(frame, 2));
    ASSERT_TRUE(frame_sees(frame, 3));
    const UavState st = agent.step(frame, {});
    EXPECT_EQ(st.pursuit, 1);
    EXPECT_EQ(agent.belief().last_seen_at(1), frame.time) << "tick " << k;
    EXPECT_EQ(agent.belief().last_seen_at(2), frame.time) << "tick " << k;
    EXPECT_EQ(agent.belief().entry_at(1).observer, 1);
    EXPECT_EQ(agent.belief().entry_at(2).observer, 1);
    EXPECT_EQ(agent.belief().last_seen_at(0), 0.0);  // the PT itself is not seen yet
    EXPECT_EQ(st.observed.size(), 2u);               // what it tells the team
  }
  // It is on its way: 1 m/s towards (50, 0) for 11 ticks.
  EXPECT_NEAR(agent.state().position.x(), 1.1, 1e-9);
}

class TeamAlgorithm : public ::testing::TestWithParam<Algorithm> {};

TEST_P(TeamAlgorithm, PursuitTargetSurveyedByATeammateCountsAsSurveyed) {
  // UAV 1 at the origin; UAV 2 (roster (100, 100)) reports being at (31, 10), committed to
  // target 3. Targets parked: 1 (30, 0), 2 (0, 40), 3 (90, 90). At t = 0 every gamma is 0: UAV 1
  // takes the nearest it may, target 1 (30 m). UAV 2's tick-2 state carries its frame-1
  // observation of target 1 (t = 0.1): UAV 1 counts its PT as surveyed and switches to target 2
  // (target 1 is now in the team's view; target 3 is UAV 2's).
  Scenario s = test::paper_scenario(GetParam());
  s.uavs = {uav_at(1, Vec2::Zero()), uav_at(2, Vec2(100.0, 100.0))};
  s.targets = {stationary_target(1, Vec2(30.0, 0.0)), stationary_target(2, Vec2(0.0, 40.0)),
               stationary_target(3, Vec2(90.0, 90.0))};
  UavAgent agent(make_mission(s), 1);

  UavState st = agent.step(empty_frame(1, 0), {teammate_state(2, 0, Vec2(100.0, 100.0), 3, 0.0)});
  ASSERT_EQ(st.pursuit, 1);
  st = agent.step(empty_frame(1, 1), {teammate_state(2, 1, Vec2(31.0, 10.0), 3, 0.0)});
  ASSERT_EQ(st.pursuit, 1);
  const Observation seen{1, 0.1, Vec2(30.1, 0.0), Vec2::Zero()};
  st = agent.step(empty_frame(1, 2), {teammate_state(2, 2, Vec2(31.0, 10.0), 3, 0.0, {seen})});
  EXPECT_EQ(agent.belief().last_seen_at(0), 0.1);
  EXPECT_EQ(agent.belief().entry_at(0).observer, 2);
  EXPECT_EQ(st.pursuit, 2);
  EXPECT_EQ(st.pursuit_since, 0.2);
}

std::string algorithm_name(const ::testing::TestParamInfo<Algorithm>& p) {
  return to_string(p.param);
}

INSTANTIATE_TEST_SUITE_P(Algorithms2And3, TeamAlgorithm,
                         ::testing::Values(Algorithm::gamma_matrix, Algorithm::voronoi),
                         algorithm_name);

TEST_P(TeamAlgorithm, ATeammatesCommittedPursuitTargetIsNotChosen) {
  // UAV 1 at the origin, targets parked at 1 (30, 0) and 2 (0, 40); UAV 2 far away at
  // (100, 100) but pursuing target 1 since t = 0 (not surveyed since). At t = 0 every gamma is 0
  // and target 1 is the nearest, yet UAV 1 takes target 2: target 1 is UAV 2's.
  Scenario s = test::paper_scenario(GetParam());
  s.uavs = {uav_at(1, Vec2::Zero()), uav_at(2, Vec2(100.0, 100.0))};
  s.targets = {stationary_target(1, Vec2(30.0, 0.0)), stationary_target(2, Vec2(0.0, 40.0))};
  UavAgent agent(make_mission(s), 1);
  const UavState st =
      agent.step(empty_frame(1, 0), {teammate_state(2, 0, Vec2(100.0, 100.0), 1, 0.0)});
  EXPECT_EQ(st.pursuit, 2);
  // Without the commitment (UAV 2 choosing), UAV 1 takes the nearest, target 1.
  UavAgent fresh(make_mission(s), 1);
  EXPECT_EQ(fresh.step(empty_frame(1, 0),
                       {teammate_state(2, 0, Vec2(100.0, 100.0), kNoTarget, 0.0)})
                .pursuit,
            1);
}

TEST_P(TeamAlgorithm, TheLargerIdLetsGoOfATargetPickedByBothInTheSameTick) {
  // Both UAVs pick target 1 at t = 0 without knowing of each other (crossing messages). At
  // tick 1 each sees the other's choice; UAV 2 (larger id, same pursuit_since) lets it go and
  // takes target 2, UAV 1 keeps target 1.
  Scenario s = test::paper_scenario(GetParam());
  s.uavs = {uav_at(1, Vec2(0.0, 0.0)), uav_at(2, Vec2(0.0, 10.0))};
  s.targets = {stationary_target(1, Vec2(30.0, 5.0)), stationary_target(2, Vec2(-60.0, 5.0))};
  const Mission mission = make_mission(s);
  UavAgent one(mission, 1);
  UavAgent two(mission, 2);
  const UavState s1 = one.step(empty_frame(1, 0), {});
  const UavState s2 = two.step(empty_frame(2, 0), {});
  ASSERT_EQ(s1.pursuit, 1);
  ASSERT_EQ(s2.pursuit, 1);
  EXPECT_EQ(one.step(empty_frame(1, 1), {s2}).pursuit, 1);
  EXPECT_EQ(two.step(empty_frame(2, 1), {s1}).pursuit, 2);
}

TEST(UavAgent, WhoChoseLaterLetsGoWhateverItsId) {
  // UAV 1 (smaller id) reaches target 1 as its second PT at t = 0.1; UAV 2 says it has pursued
  // target 1 since t = 0. UAV 1 chose later, so it is UAV 1 that lets go, and takes target 2.
  //   t = 0: targets 3 (20.05, 0) 20.05 m (just outside R), 1 (0, 30), 2 (-50, 0); every gamma 0,
  //          UAV 2 choosing: the nearest element of Gamma is UAV 1's to target 3.
  //   t = 0.1: UAV 1, now at (0.1, 0), sees target 3 at 19.95 m: surveyed; next nearest is 1.
  //   t = 0.2: UAV 2's state shows target 1 chosen at t = 0 < 0.1.
  Scenario s = test::paper_scenario(Algorithm::gamma_matrix);
  s.uavs = {uav_at(1, Vec2::Zero()), uav_at(2, Vec2(100.0, 100.0))};
  s.targets = {stationary_target(1, Vec2(0.0, 30.0)), stationary_target(2, Vec2(-50.0, 0.0)),
               stationary_target(3, Vec2(20.05, 0.0))};
  const WorldSim world(s, std::make_shared<FlatTerrain>());
  UavAgent agent(make_mission(s), 1);
  const UavState idle2 = teammate_state(2, 0, Vec2(100.0, 100.0), kNoTarget, 0.0);
  CameraFrame f0 = frame_for(world, 0, agent);
  ASSERT_TRUE(f0.seen.empty());
  ASSERT_EQ(agent.step(f0, {idle2}).pursuit, 3);
  const CameraFrame f1 = frame_for(world, 1, agent);
  ASSERT_TRUE(frame_sees(f1, 3));
  UavState st = agent.step(f1, {idle2});
  ASSERT_EQ(st.pursuit, 1);
  ASSERT_DOUBLE_EQ(st.pursuit_since, 0.1);
  st = agent.step(frame_for(world, 2, agent),
                  {teammate_state(2, 2, Vec2(100.0, 100.0), 1, 0.0)});
  EXPECT_EQ(st.pursuit, 2);
}

TEST(UavAgent, Algorithm1DoesNotListenToTeammates) {
  // The same messages under Algorithm 1: nothing is shared, the PT stays.
  Scenario s = test::paper_scenario(Algorithm::single_uav);
  s.uavs = {uav_at(1, Vec2::Zero()), uav_at(2, Vec2(100.0, 100.0))};
  s.targets = {stationary_target(1, Vec2(30.0, 0.0)), stationary_target(2, Vec2(0.0, 40.0)),
               stationary_target(3, Vec2(90.0, 90.0))};
  UavAgent agent(make_mission(s), 1);
  agent.step(empty_frame(1, 0), {teammate_state(2, 0, Vec2(100.0, 100.0), 3, 0.0)});
  const Observation seen{1, 0.1, Vec2(30.1, 0.0), Vec2::Zero()};
  const UavState st =
      agent.step(empty_frame(1, 1), {teammate_state(2, 1, Vec2(31.0, 10.0), 3, 0.0, {seen})});
  EXPECT_EQ(agent.belief().last_seen_at(0), 0.0);
  EXPECT_EQ(st.pursuit, 1);
}

// UAV 2 at the origin heading +x, UAV 1 reported 3 m ahead at (3, 0) (inside d_safe = 5).
Scenario close_pair(AvoidanceMode mode) {
  Scenario s = test::paper_scenario(Algorithm::gamma_matrix);
  s.uav.d_safe = 5.0;
  s.uav.avoidance = mode;
  s.uavs = {uav_at(1, Vec2(3.0, 0.0)), uav_at(2, Vec2::Zero())};
  s.targets = {stationary_target(1, Vec2(50.0, 50.0)), stationary_target(2, Vec2(-50.0, 50.0))};
  return s;
}

TEST(UavAgent, HoldsWhenASmallerIdIsWithinDsafe) {
  UavAgent agent(make_mission(close_pair(AvoidanceMode::hold)), 2);
  const UavState st =
      agent.step(empty_frame(2, 0), {teammate_state(1, 0, Vec2(3.0, 0.0), kNoTarget, 0.0)});
  EXPECT_EQ(st.mode, UavMode::avoiding);
  EXPECT_EQ(st.speed, 0.0);
  EXPECT_EQ(st.turn_rate, 0.0);
  EXPECT_EQ(st.position, Vec2::Zero());
  EXPECT_EQ(st.heading, Vec2(1.0, 0.0));
}

TEST(UavAgent, BacksAwayWhenASmallerIdIsWithinDsafe) {
  // Away from (3, 0) is -x, straight behind: v = -Vmax and no turn (F of opposite vectors is 0):
  // after one tick the UAV is at (-0.1, 0), 3.1 m from UAV 1.
  UavAgent agent(make_mission(close_pair(AvoidanceMode::back_away)), 2);
  const UavState st =
      agent.step(empty_frame(2, 0), {teammate_state(1, 0, Vec2(3.0, 0.0), kNoTarget, 0.0)});
  EXPECT_EQ(st.mode, UavMode::avoiding);
  EXPECT_EQ(st.speed, -1.0);
  EXPECT_NEAR(st.position.x(), -0.1, 1e-12);
  EXPECT_NEAR(st.position.y(), 0.0, 1e-12);
  EXPECT_GT((st.position - Vec2(3.0, 0.0)).norm(), 3.0);
}

TEST(UavAgent, TheSmallerIdDoesNotYieldAndNobodyYieldsAtDsafe) {
  const Mission mission = make_mission(close_pair(AvoidanceMode::hold));
  UavAgent first(mission, 1);
  const UavState st1 =
      first.step(empty_frame(1, 0), {teammate_state(2, 0, Vec2::Zero(), kNoTarget, 0.0)});
  EXPECT_EQ(st1.mode, UavMode::pursuing);
  EXPECT_EQ(std::abs(st1.speed), 1.0);
  // UAV 2 with UAV 1 exactly 5 m away: it carries on.
  UavAgent second(mission, 2);
  const UavState st2 =
      second.step(empty_frame(2, 0), {teammate_state(1, 0, Vec2(3.0, 4.0), kNoTarget, 0.0)});
  EXPECT_EQ(st2.mode, UavMode::pursuing);
  EXPECT_NE(st2.position, Vec2::Zero());
}

TEST(UavAgent, KeepApartHoldsBothUavsOfAPairFromClosingIn) {
  // GIVEN keep_apart (acts within 5 + 2.25 x 1 x 0.1 = 5.225 m), UAV 1 at the origin heading +x,
  //       UAV 2 reported 5.2 m ahead at (5.2, 0), both targets ahead at (50, +-5)
  Scenario s = close_pair(AvoidanceMode::keep_apart);
  s.uavs = {uav_at(1, Vec2::Zero()), uav_at(2, Vec2(5.2, 0.0), kPi)};
  s.targets = {stationary_target(1, Vec2(50.0, 5.0)), stationary_target(2, Vec2(50.0, -5.0))};
  const Mission mission = make_mission(s);
  // WHEN UAV 1 (the smaller id, which the paper's rule lets carry on) steps
  // THEN its step forwards, to its target ahead, would close in on UAV 2: it holds position,
  //      turning on, in mode avoiding.
  UavAgent first(mission, 1);
  const UavState st1 =
      first.step(empty_frame(1, 0), {teammate_state(2, 0, Vec2(5.2, 0.0), kNoTarget, 0.0)});
  EXPECT_NE(st1.pursuit, kNoTarget);
  EXPECT_EQ(st1.mode, UavMode::avoiding);
  EXPECT_EQ(st1.speed, 0.0);
  EXPECT_EQ(st1.position, Vec2::Zero());
  EXPECT_NE(st1.heading, Vec2(1.0, 0.0));
  // AND UAV 2 (heading -x) backs away from UAV 1 along +x: v = -Vmax, to (5.3, 0).
  UavAgent second(mission, 2);
  const UavState st2 =
      second.step(empty_frame(2, 0), {teammate_state(1, 0, Vec2::Zero(), kNoTarget, 0.0)});
  EXPECT_EQ(st2.mode, UavMode::avoiding);
  EXPECT_EQ(st2.speed, -1.0);
  EXPECT_NEAR(st2.position.x(), 5.3, 1e-12);
  // With the teammate beyond 5.225 m the smaller id is not held.
  UavAgent free(mission, 1);
  const UavState st3 =
      free.step(empty_frame(1, 0), {teammate_state(2, 0, Vec2(5.3, 0.0), kNoTarget, 0.0)});
  EXPECT_EQ(st3.mode, UavMode::pursuing);
  EXPECT_EQ(st3.speed, 1.0);
  // The larger id backs away from 8.079 m on (keep_apart_yield_distance), not beyond.
  UavAgent yielding(mission, 2), not_yet(mission, 2);
  EXPECT_EQ(yielding.step(empty_frame(2, 0), {teammate_state(1, 0, Vec2(-2.8, 0.0), kNoTarget, 0.0)})
                .mode,
            UavMode::avoiding);
  EXPECT_NE(not_yet.step(empty_frame(2, 0), {teammate_state(1, 0, Vec2(-2.9, 0.0), kNoTarget, 0.0)})
                .mode,
            UavMode::avoiding);
}

// Two UAVs flying head-on along y = 50 to targets 2 m apart in the middle (each the nearer one's,
// so Algorithm 3 gives one to each), stepped as the lockstep runner steps them; the smallest
// distance between them over 60 s.
double smallest_distance_head_on(AvoidanceMode mode) {
  Scenario s = test::paper_scenario(Algorithm::voronoi, 60.0);
  s.uav.avoidance = mode;
  s.uavs = {uav_at(1, Vec2(10.0, 50.0)), uav_at(2, Vec2(90.0, 50.5), kPi)};
  s.targets = {stationary_target(1, Vec2(49.0, 50.0)), stationary_target(2, Vec2(51.0, 50.0))};
  const Mission mission = make_mission(s);
  UavAgent a(mission, 1), b(mission, 2);
  std::vector<UavState> team{a.initial_state(), b.initial_state()};
  double smallest = (team[0].position - team[1].position).norm();
  for (Tick k = 0; k < 600; ++k) {
    team = {a.step(empty_frame(1, k), team), b.step(empty_frame(2, k), team)};
    smallest = std::min(smallest, (team[0].position - team[1].position).norm());
  }
  return smallest;
}

TEST(UavAgent, KeepApartKeepsAHeadOnPairDsafeApartWhereThePapersRuleDoesNot) {
  // GIVEN two UAVs 80 m apart flying at each other to targets 2 m apart (nobody sees a target,
  //       the camera frames are empty, so both keep pursuing)
  // THEN with keep_apart they never come closer than d_safe = 5 m; with the paper's back_away
  //      the smaller id carries on into the yielding one and they do.
  EXPECT_GE(smallest_distance_head_on(AvoidanceMode::keep_apart), 5.0);
  EXPECT_LT(smallest_distance_head_on(AvoidanceMode::back_away), 5.0);
}

TEST(UavAgent, ATargetSeenAtTickZeroReplacesItsBriefing) {
  // Target 1 parked at (5, 0) under the UAV: the camera measures (5.3, 0.2) at t = 0. The belief
  // takes it (observer 1, not the briefing's 0), and the UAV does not pursue a target in view:
  // the PT is target 2.
  Scenario s = test::paper_scenario(Algorithm::single_uav);
  s.uavs = {uav_at(1, Vec2::Zero())};
  s.targets = {stationary_target(1, Vec2(5.0, 0.0)), stationary_target(2, Vec2(60.0, 0.0))};
  UavAgent agent(make_mission(s), 1);
  CameraFrame frame = empty_frame(1, 0);
  frame.seen = {{1, 0.0, Vec2(5.3, 0.2), Vec2(0.01, 0.0)}};
  const UavState st = agent.step(frame, {});
  const TargetBeliefEntry& e = agent.belief().entry_at(0);
  EXPECT_EQ(e.observer, 1);
  EXPECT_EQ(e.last_seen, 0.0);
  EXPECT_EQ(e.measurement.position, Vec2(5.3, 0.2));
  EXPECT_EQ(st.pursuit, 2);
  EXPECT_EQ(st.tick, 1);
  EXPECT_DOUBLE_EQ(st.time, 0.1);
  ASSERT_EQ(st.observed.size(), 1u);
  EXPECT_EQ(st.observed[0].target, 1);
}

}  // namespace
}  // namespace uavcov
