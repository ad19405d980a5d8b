// Round trips through the wire types, and the malformed samples every receiver must drop.
#include "default_mission.hpp"
#include "briefing.hpp"
#include "scenario_loader.hpp"
#include "wire_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace uavcov::wire {
namespace {

const uavcov::Mission& fig9() {
  static const uavcov::Mission m =
      make_mission(load_scenario_text(default_mission_yaml(), kDefaultMissionName, {}));
  return m;
}

const Expectations kExpect{&fig9()};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

uavcov::Observation observation(TargetId target, double time) {
  return {target, time, {12.5, 40.25}, {0.125, -0.2}};
}

uavcov::UavState state(UavId uav, Tick tick) {
  uavcov::UavState s;
  s.uav = uav;
  s.tick = tick;
  s.time = 0.1 * static_cast<double>(tick);
  s.position = {33.0, 44.5};
  s.heading = uavcov::Vec2(3.0, 4.0).normalized();
  s.speed = -0.75;
  s.turn_rate = 0.125;
  s.pursuit = 3;
  s.pursuit_since = 1.5;
  s.mode = UavMode::avoiding;
  s.observed = {observation(2, s.time - 0.1), observation(5, s.time - 0.1)};
  return s;
}

uavcov::CameraFrame frame(UavId uav, Tick tick) {
  return {uav, tick, 0.1 * static_cast<double>(tick), {observation(1, 0.1 * static_cast<double>(tick))}, 2};
}

void expect_same(const uavcov::UavState& a, const uavcov::UavState& b) {
  EXPECT_EQ(a.uav, b.uav);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.turn_rate, b.turn_rate);
  EXPECT_EQ(a.pursuit, b.pursuit);
  EXPECT_EQ(a.pursuit_since, b.pursuit_since);
  EXPECT_EQ(a.mode, b.mode);
  ASSERT_EQ(a.observed.size(), b.observed.size());
  for (std::size_t i = 0; i < a.observed.size(); ++i) {
    EXPECT_EQ(a.observed[i].target, b.observed[i].target);
    EXPECT_EQ(a.observed[i].position, b.observed[i].position);
    EXPECT_EQ(a.observed[i].velocity, b.observed[i].velocity);
  }
}

TEST(WireConvert, UavStateRoundTripsExactly) {
  const uavcov::UavState s = state(2, 17);
  std::string why;
  const auto back = from_wire(to_wire(s, "m", 42), kExpect, &why);
  ASSERT_TRUE(back) << why;
  expect_same(s, *back);
}

TEST(WireConvert, ClockCarriesStatesAndFramesOfItsTick) {
  ClockTick tick;
  tick.tick = 17;
  tick.time = 1.7;
  tick.barrier_timeouts = 3;
  tick.states = {state(1, 17), state(2, 16)};
  tick.frames = {frame(1, 17), frame(2, 17)};
  std::string why;
  const auto back = from_wire(to_wire(tick, "m"), kExpect, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->tick, 17);
  EXPECT_EQ(back->barrier_timeouts, 3u);
  ASSERT_EQ(back->states.size(), 2u);
  expect_same(tick.states[1], back->states[1]);
  ASSERT_EQ(back->frames.size(), 2u);
  EXPECT_EQ(back->frames[1].uav, 2);
  EXPECT_EQ(back->frames[1].occluded, 2);
  ASSERT_EQ(back->frames[1].seen.size(), 1u);
  EXPECT_EQ(back->frames[1].seen[0].position, tick.frames[1].seen[0].position);
}

TEST(WireConvert, TruthFrameRoundTripsSortedByTarget) {
  std::vector<uavcov::TargetTruth> truth;
  for (TargetId id : {5, 1, 3, 2, 4}) truth.push_back({id, 9, 0.9, {1.0 * id, 2.0, 0.5}, {0.1, 0.0}});
  std::string why;
  const auto back = from_wire(to_wire(9, 0.9, truth, "m"), kExpect, &why);
  ASSERT_TRUE(back) << why;
  ASSERT_EQ(back->size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ((*back)[i].target, static_cast<TargetId>(i + 1));
    EXPECT_EQ((*back)[i].tick, 9);
    EXPECT_EQ((*back)[i].position.x(), 1.0 * static_cast<double>(i + 1));
  }
}

TEST(WireConvert, MissionRoundTripsRosterAndPriors) {
  MissionRuntime runtime{"fig9-1", TimeMode::realtime, 4.0};
  MissionRuntime received;
  std::string why;
  const auto back = from_wire(to_wire(fig9(), runtime), &received, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(received.mission_id, "fig9-1");
  EXPECT_EQ(received.mode, TimeMode::realtime);
  EXPECT_EQ(received.rate, 4.0);
  ASSERT_EQ(back->scenario.uavs.size(), fig9().scenario.uavs.size());
  ASSERT_EQ(back->priors.size(), fig9().priors.size());
  for (std::size_t i = 0; i < back->priors.size(); ++i) {
    EXPECT_EQ(back->priors[i].target, fig9().priors[i].target);
    EXPECT_EQ(back->priors[i].position, fig9().priors[i].position);
  }
}

TEST(WireConvert, MissionCarriesTheTerrainTheUavsPlanFor) {
  // The rollout planner plans for half the highest point of procedural ground: a UAV over the
  // bus must get the height the in-process one reads from the scenario (it once got the
  // default, 8 m, and flew another mission).
  uavcov::Mission m = fig9();
  m.scenario.terrain.kind = TerrainKind::procedural;
  m.scenario.terrain.max_height = 3.5;
  m.scenario.terrain.z_safe = 4.0;
  std::string why;
  const auto back = from_wire(to_wire(m, {"m-1", TimeMode::lockstep, 1.0}), nullptr, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->scenario.terrain.kind, TerrainKind::procedural);
  EXPECT_EQ(back->scenario.terrain.max_height, 3.5);
  EXPECT_EQ(back->scenario.terrain.z_safe, 4.0);
  wire::Mission w = to_wire(m, {"m-1", TimeMode::lockstep, 1.0});
  w.terrain_max_height_m(-1.0);
  EXPECT_FALSE(from_wire(w, nullptr, &why));
  EXPECT_NE(why.find("terrain max height"), std::string::npos) << why;
}

// Each malformed state must be dropped with a reason.
struct BadState {
  const char* name;
  void (*spoil)(wire::UavState&);
};

class MalformedState : public ::testing::TestWithParam<BadState> {};

TEST_P(MalformedState, IsDroppedWithAReason) {
  wire::UavState w = to_wire(state(1, 4), "m", 1);
  GetParam().spoil(w);
  std::string why;
  EXPECT_FALSE(from_wire(w, kExpect, &why));
  EXPECT_FALSE(why.empty());
}

INSTANTIATE_TEST_SUITE_P(
    EveryField, MalformedState,
    ::testing::Values(
        BadState{"nan_position", [](wire::UavState& w) { w.position_m().x(kNaN); }},
        BadState{"infinite_position", [](wire::UavState& w) { w.position_m().y(kInf); }},
        BadState{"far_position", [](wire::UavState& w) { w.position_m().y(1e9); }},
        BadState{"heading_not_unit", [](wire::UavState& w) { w.heading().x(2.0); }},
        BadState{"nan_speed", [](wire::UavState& w) { w.speed_mps(kNaN); }},
        BadState{"huge_speed", [](wire::UavState& w) { w.speed_mps(1e6); }},
        BadState{"unknown_uav", [](wire::UavState& w) { w.uav_id(99); }},
        BadState{"negative_uav", [](wire::UavState& w) { w.uav_id(-1); }},
        BadState{"unknown_pursuit", [](wire::UavState& w) { w.pursuit_target(77); }},
        BadState{"mode_out_of_range", [](wire::UavState& w) { w.mode(200); }},
        BadState{"negative_time", [](wire::UavState& w) { w.time_s(-1.0); }},
        BadState{"tick_out_of_range", [](wire::UavState& w) { w.tick(1ULL << 50); }},
        BadState{"observation_of_unknown_target",
                 [](wire::UavState& w) { w.observed()[0].target_id(1234); }},
        BadState{"observation_nan_velocity",
                 [](wire::UavState& w) { w.observed()[1].velocity_mps().x(kNaN); }}),
    [](const ::testing::TestParamInfo<BadState>& p) { return std::string(p.param.name); });

TEST(WireConvert, ClockWithAFrameOfAnotherTickIsDropped) {
  ClockTick tick;
  tick.tick = 5;
  tick.frames = {frame(1, 4)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick, "m"), kExpect, &why));
  EXPECT_EQ(why, "a camera frame of another tick");
}

TEST(WireConvert, ClockWithTwoStatesOfOneUavIsDropped) {
  ClockTick tick;
  tick.tick = 5;
  tick.states = {state(1, 5), state(1, 4)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick, "m"), kExpect, &why));
  EXPECT_EQ(why, "two states of one UAV");
}

TEST(WireConvert, ClockWithAStateFromTheFutureIsDropped) {
  ClockTick tick;
  tick.tick = 5;
  tick.states = {state(2, 6)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick, "m"), kExpect, &why));
  EXPECT_EQ(why, "a state from the future");
}

TEST(WireConvert, ClockWithAMalformedStateIsDropped) {
  ClockTick tick;
  tick.tick = 5;
  tick.states = {state(2, 5)};
  wire::Clock w = to_wire(tick, "m");
  w.states()[0].position_m().x(kNaN);
  std::string why;
  EXPECT_FALSE(from_wire(w, kExpect, &why));
}

TEST(WireConvert, TruthFrameMissingATargetIsDropped) {
  std::vector<uavcov::TargetTruth> truth;
  for (TargetId id : {1, 2, 3, 4}) truth.push_back({id, 0, 0.0, {1.0, 2.0, 0.0}, {0.0, 0.0}});
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(0, 0.0, truth, "m"), kExpect, &why));
  EXPECT_EQ(why, "not one row per target of the mission");
}

TEST(WireConvert, TruthFrameWithADuplicateTargetIsDropped) {
  std::vector<uavcov::TargetTruth> truth;
  for (TargetId id : {1, 2, 3, 4, 4}) truth.push_back({id, 0, 0.0, {1.0, 2.0, 0.0}, {0.0, 0.0}});
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(0, 0.0, truth, "m"), kExpect, &why));
  EXPECT_EQ(why, "two rows of one target");
}

TEST(WireConvert, TruthFrameWithNonFiniteHeightIsDropped) {
  std::vector<uavcov::TargetTruth> truth;
  for (TargetId id : {1, 2, 3, 4, 5}) truth.push_back({id, 0, 0.0, {1.0, 2.0, 0.0}, {0.0, 0.0}});
  truth[2].position.z() = kInf;
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(0, 0.0, truth, "m"), kExpect, &why));
  EXPECT_EQ(why, "z not finite");
}

TEST(WireConvert, BeliefOfAnUnknownObserverIsDropped) {
  uavcov::BeliefSnapshot b{1, 3.0, {{2, 2.5, observation(2, 2.5), 9}}};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(b, "m"), kExpect, &why));
  EXPECT_EQ(why, "unknown observer id");
}

}  // namespace
}  // namespace uavcov::wire
