// Round trips through the wire types, whole structures compared with their defaulted ==, and
// the malformed samples every receiver must drop.
#include "default_mission.hpp"
#include "briefing.hpp"
#include "scenario_loader.hpp"
#include "limits.hpp"
#include "uavcovPubSubTypes.h"
#include "wire_convert.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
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
  s.partition = {1, 2, 0, 2, 1};  // figure 9's five targets split between UAVs 1 and 2
  s.sequence = static_cast<std::uint64_t>(tick) + 3;
  return s;
}

uavcov::CameraFrame frame(UavId uav, Tick tick) {
  return {uav, tick, 0.1 * static_cast<double>(tick), {observation(1, 0.1 * static_cast<double>(tick))}, 2};
}

TEST(WireConvert, UavStateRoundTripsWhole) {
  const StateSample sent{"m", 42, state(2, 17)};
  std::string why;
  const auto back = from_wire(to_wire(sent), kExpect, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(*back, sent);
}

TEST(WireConvert, ClockRoundTripsWholeWithStatesAndFramesOfItsTick) {
  ClockSample sent;
  sent.mission_id = "m";
  sent.tick = 17;
  sent.time = 1.7;
  sent.barrier_timeouts = 3;
  sent.states = {state(1, 17), state(2, 16)};
  sent.frames = {frame(1, 17), frame(2, 17)};
  sent.dropped = {{"tick ahead of the receiver's clock", 2}, {"malformed: NaN", 1}};
  std::string why;
  const auto back = from_wire(to_wire(sent), kExpect, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(*back, sent);
}

TEST(WireConvert, TruthFrameRoundTripsSortedByTarget) {
  TruthSample sent{"m", 9, 0.9, {}};
  for (TargetId id : {5, 1, 3, 2, 4}) {
    sent.targets.push_back({id, 9, 0.9, {1.0 * id, 2.0, 0.5}, {0.1, 0.0}});
  }
  std::string why;
  const auto back = from_wire(to_wire(sent), kExpect, &why);
  ASSERT_TRUE(back) << why;
  std::sort(sent.targets.begin(), sent.targets.end(),
            [](const auto& a, const auto& b) { return a.target < b.target; });
  EXPECT_EQ(*back, sent);
}

TEST(WireConvert, BeliefSnapshotRoundTripsWhole) {
  BeliefSample sent;
  sent.mission_id = "m";
  sent.snapshot = {1, 3.0, {{2, 2.5, observation(2, 2.5), 2}, {4, 0.0, observation(4, 0.0), 0}}, {}};
  sent.dropped["pose outside the region"] = 4;
  sent.faults["another writer publishes this UAV's id"] = 1;
  std::string why;
  const auto back = from_wire(to_wire(sent), kExpect, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(*back, sent);
}

TEST(WireConvert, BeliefSnapshotCarriesWhatItsUavReceivedFromWhom) {
  BeliefSample sent{"m", {1, 3.0, {{2, 2.5, observation(2, 2.5), 2}}, {}}, {}, {}};
  std::vector<std::uint32_t> ages(kAgeBins, 0);
  ages[0] = 20;
  ages[3] = 7;
  ages[kAgeBins - 1] = 1;
  sent.snapshot.links = {{2, 4, 30, 19, 6, ages}};
  std::string why;
  const auto back = from_wire(to_wire(sent), kExpect, &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(*back, sent);
}

TEST(WireConvert, InconsistentLinkReceiptsAreDropped) {
  const auto dropped = [](const uavcov::LinkReceipt& r) {
    const BeliefSample sent{"m", {1, 3.0, {}, {r}}, {}, {}};
    std::string why;
    const bool refused = !from_wire(to_wire(sent), kExpect, &why).has_value();
    return refused && !why.empty();
  };
  using R = uavcov::LinkReceipt;
  EXPECT_TRUE(dropped(R{1, 0, 5, 3, 0, {}}));    // from itself
  EXPECT_TRUE(dropped(R{9, 0, 5, 3, 0, {}}));    // not in the roster
  EXPECT_TRUE(dropped(R{2, 6, 5, 0, 0, {}}));    // newest before first
  EXPECT_TRUE(dropped(R{2, 1, 5, 9, 0, {}}));    // more received than sent
  EXPECT_TRUE(dropped(R{2, 1, 5, 3, -1, {}}));   // negative outage
  EXPECT_FALSE(dropped(R{2, 1, 5, 5, 0, {}}));
}

TEST(WireConvert, TheLinkModelTravelsWithTheBriefing) {
  Scenario s = load_scenario_text(default_mission_yaml(), kDefaultMissionName,
                                  {"comm.loss=0.25", "comm.burst.mean_length=4",
                                   "comm.burst.bad_fraction=0.2", "comm.burst.loss_good=0.01",
                                   "comm.range.kind=log_distance", "comm.range.shadowing_db=3.5",
                                   "comm.range.threshold_dbm=-77", "comm.latency.fixed_ticks=2",
                                   "comm.latency.jitter_ticks=3", "comm.max_age=2.5",
                                   "comm.dead_reckoning=false", "comm.radio=best_effort"});
  const MissionSample sent{"mission-7", TimeMode::lockstep, 1.0,
                           as_briefed(make_mission(s), "mission-7")};
  ASSERT_TRUE(sent.mission.scenario.comm.enabled);
  std::string why;
  const auto back = from_wire(to_wire(sent), &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->mission.scenario.comm, s.comm);
  EXPECT_EQ(*back, sent);
}

// The whole briefing of every shipped scenario arrives as the world meant it (as_briefed),
// field for field: a field added to the scenario and forgotten on the wire fails here.
TEST(WireConvert, EveryShippedBriefingRoundTripsWhole) {
  int scenarios = 0;
  for (const auto& entry : std::filesystem::directory_iterator(UAVCOV_SCENARIO_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    ++scenarios;
    const Scenario scenario = load_scenario_file(entry.path().string());
    for (const TimeMode mode : {TimeMode::lockstep, TimeMode::realtime}) {
      const MissionSample sent{"mission-7", mode, 2.5,
                               as_briefed(make_mission(scenario), "mission-7")};
      std::string why;
      const auto back = from_wire(to_wire(sent), &why);
      ASSERT_TRUE(back) << entry.path() << ": " << why;
      EXPECT_EQ(*back, sent) << entry.path();
    }
  }
  EXPECT_GE(scenarios, 10);
}

TEST(WireConvert, TheBriefingLeavesOutOnlyWhatTheTeamMustNotOrNeedNotKnow) {
  Scenario s = load_scenario_file(std::string(UAVCOV_SCENARIO_DIR) + "/random_walk.yaml");
  s.terrain.kind = TerrainKind::procedural;
  s.terrain.seed = 9;
  s.terrain.hills = 3;
  s.terrain.max_height = 4.0;
  const uavcov::Mission full = make_mission(s);
  const uavcov::Mission briefed = as_briefed(full, "m");
  // Deliberately not sent: how the ground and the off-path targets are made, where the file was.
  EXPECT_EQ(briefed.scenario.source_path, "mission m");
  EXPECT_EQ(briefed.scenario.terrain.seed, TerrainSpec{}.seed);
  EXPECT_EQ(briefed.scenario.terrain.hills, TerrainSpec{}.hills);
  EXPECT_EQ(briefed.scenario.targets[0].motion, MotionSpec{});
  EXPECT_NE(full.scenario.targets[0].motion, MotionSpec{});
  // Sent: what the UAVs plan with.
  EXPECT_EQ(briefed.scenario.terrain.kind, TerrainKind::procedural);
  EXPECT_EQ(briefed.scenario.terrain.max_height, 4.0);
  EXPECT_EQ(briefed.priors, full.priors);
  EXPECT_EQ(briefed.scenario.uavs, full.scenario.uavs);
  EXPECT_EQ(briefed.scenario.uav, full.scenario.uav);
  EXPECT_EQ(briefed.scenario.estimation, full.scenario.estimation);
}

TEST(WireConvert, MissionCarriesEveryAvoidanceModeAndNoOther) {
  // GIVEN the figure 9 briefing with each avoidance mode in turn
  // THEN it arrives as sent; an octet past the last mode (keep_apart = 2) is dropped.
  std::string why;
  for (AvoidanceMode mode :
       {AvoidanceMode::hold, AvoidanceMode::back_away, AvoidanceMode::keep_apart}) {
    MissionSample m{"fig9-1", TimeMode::lockstep, 1.0, fig9()};
    m.mission.scenario.uav.avoidance = mode;
    const auto back = from_wire(to_wire(m), &why);
    ASSERT_TRUE(back) << why;
    EXPECT_EQ(back->mission.scenario.uav.avoidance, mode);
  }
  wire::Mission bad = to_wire(MissionSample{"fig9-1", TimeMode::lockstep, 1.0, fig9()});
  bad.avoidance(3);
  EXPECT_FALSE(from_wire(bad, &why));
}

TEST(WireConvert, MissionCarriesTheSearchModeAndTheHelpAge) {
  // A distributed UAV must join searches as the in-process one does.
  std::string why;
  for (SearchMode mode : {SearchMode::alone, SearchMode::team, SearchMode::front, SearchMode::likely}) {
    MissionSample m{"fig9-1", TimeMode::lockstep, 1.0, fig9()};
    m.mission.scenario.estimation.search = mode;
    m.mission.scenario.estimation.help_age = 42.5;
    const auto back = from_wire(to_wire(m), &why);
    ASSERT_TRUE(back) << why;
    EXPECT_EQ(back->mission.scenario.estimation.search, mode);
    EXPECT_EQ(back->mission.scenario.estimation.help_age, 42.5);
  }
  wire::Mission bad = to_wire(MissionSample{"fig9-1", TimeMode::lockstep, 1.0, fig9()});
  bad.search_mode(4);  // one past likely
  EXPECT_FALSE(from_wire(bad, &why));
  bad = to_wire(MissionSample{"fig9-1", TimeMode::lockstep, 1.0, fig9()});
  bad.help_age_s(-1.0);
  EXPECT_FALSE(from_wire(bad, &why));
}

TEST(WireConvert, MissionCarriesTheTerrainTheUavsPlanFor) {
  // The rollout planner plans for half the highest point of procedural ground: a UAV over the
  // bus must get the height the in-process one reads from the scenario (it once got the
  // default, 8 m, and flew another mission).
  MissionSample m{"m-1", TimeMode::lockstep, 1.0, fig9()};
  m.mission.scenario.terrain.kind = TerrainKind::procedural;
  m.mission.scenario.terrain.max_height = 3.5;
  m.mission.scenario.terrain.z_safe = 4.0;
  std::string why;
  const auto back = from_wire(to_wire(m), &why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->mission.scenario.terrain.kind, TerrainKind::procedural);
  EXPECT_EQ(back->mission.scenario.terrain.max_height, 3.5);
  EXPECT_EQ(back->mission.scenario.terrain.z_safe, 4.0);
  wire::Mission w = to_wire(m);
  w.terrain_max_height_m(-1.0);
  EXPECT_FALSE(from_wire(w, &why));
  EXPECT_NE(why.find("terrain max height"), std::string::npos) << why;
}

// Each malformed state must be dropped with a reason.
struct BadState {
  const char* name;
  void (*spoil)(wire::UavState&);
};

class MalformedState : public ::testing::TestWithParam<BadState> {};

TEST_P(MalformedState, IsDroppedWithAReason) {
  wire::UavState w = to_wire(StateSample{"m", 1, state(1, 4)});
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
                 [](wire::UavState& w) { w.observed()[1].velocity_mps().x(kNaN); }},
        BadState{"partition_of_other_targets",
                 [](wire::UavState& w) { w.partition().push_back(1); }},
        BadState{"partition_of_an_unknown_uav", [](wire::UavState& w) { w.partition()[2] = 9; }}),
    [](const ::testing::TestParamInfo<BadState>& p) { return std::string(p.param.name); });

TEST(WireConvert, ClockWithAFrameOfAnotherTickIsDropped) {
  ClockSample tick;
  tick.tick = 5;
  tick.frames = {frame(1, 4)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick), kExpect, &why));
  EXPECT_EQ(why, "a camera frame of another tick");
}

TEST(WireConvert, ClockWithTwoStatesOfOneUavIsDropped) {
  ClockSample tick;
  tick.tick = 5;
  tick.states = {state(1, 5), state(1, 4)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick), kExpect, &why));
  EXPECT_EQ(why, "two states of one UAV");
}

TEST(WireConvert, ClockWithTwoStatesOfOneUavOutOfOrderIsDropped) {
  // The world writes states by id; a clock that does not is searched, and a repeat still found.
  ClockSample tick;
  tick.tick = 5;
  tick.states = {state(2, 5), state(1, 5), state(2, 4)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick), kExpect, &why));
  EXPECT_EQ(why, "two states of one UAV");
  tick.states.pop_back();
  EXPECT_TRUE(from_wire(to_wire(tick), kExpect, &why)) << why;
}

// A lockstep UAV's reader (bus::ReaderOptions::only_frame_of): its own frame, every state.
TEST(WireConvert, ClockForOneUavKeepsOnlyItsFrameAndEveryState) {
  ClockSample sent;
  sent.mission_id = "m";
  sent.tick = 17;
  sent.time = 1.7;
  sent.states = {state(1, 17), state(2, 16)};
  sent.frames = {frame(1, 17), frame(2, 17)};
  Expectations for_uav_2 = kExpect;
  for_uav_2.only_frame_of = 2;
  std::string why;
  const auto back = from_wire(to_wire(sent), for_uav_2, &why);
  ASSERT_TRUE(back) << why;
  ClockSample expected = sent;
  expected.frames = {frame(2, 17)};
  EXPECT_EQ(*back, expected);
}

TEST(WireConvert, ClockForOneUavStillDropsWhatIsWrongWithTheOtherFrames) {
  Expectations for_uav_2 = kExpect;
  for_uav_2.only_frame_of = 2;
  ClockSample tick;
  tick.tick = 5;
  std::string why;
  tick.frames = {frame(1, 4), frame(2, 5)};
  EXPECT_FALSE(from_wire(to_wire(tick), for_uav_2, &why));
  EXPECT_EQ(why, "a camera frame of another tick");
  tick.frames = {frame(1, 5), frame(1, 5), frame(2, 5)};
  EXPECT_FALSE(from_wire(to_wire(tick), for_uav_2, &why));
  EXPECT_EQ(why, "two camera frames of one UAV");
  tick.frames = {frame(9, 5), frame(2, 5)};
  EXPECT_FALSE(from_wire(to_wire(tick), for_uav_2, &why));
  EXPECT_EQ(why, "unknown UAV id");
  tick.frames = {frame(1, 5), frame(2, 5), frame(2, 5)};
  EXPECT_FALSE(from_wire(to_wire(tick), for_uav_2, &why));
  EXPECT_EQ(why, "two camera frames of one UAV");
  // Its own frame is checked whole; the others' observations are not read at all.
  tick.frames = {frame(1, 5), frame(2, 5)};
  wire::Clock w = to_wire(tick);
  w.frames()[1].seen()[0].velocity_mps().x(kNaN);
  EXPECT_FALSE(from_wire(w, for_uav_2, &why));
  EXPECT_EQ(why, "observation velocity is not finite or out of range");
  w = to_wire(tick);
  w.frames()[0].seen()[0].velocity_mps().x(kNaN);
  EXPECT_TRUE(from_wire(w, for_uav_2, &why)) << why;
  EXPECT_FALSE(from_wire(w, kExpect, &why));
}

// Ids are tried as places first (1..n, every shipped scenario's); any other roster is searched.
TEST(WireConvert, IdsThatAreNotTheirPlacesAreFoundAndUnknownOnesDropped) {
  const uavcov::Mission mission = make_mission(load_scenario_text(
      "name: ids\nduration: 10\nregion: {width: 100, height: 100}\nteam:\n"
      "  - {id: 7, position: [10, 10], heading_deg: 0}\n"
      "  - {id: 3, position: [50, 50], heading_deg: 0}\n"
      "targets:\n"
      "  - {id: 20, speed: 0.2, path: {kind: loop, points: [[1, 1], [9, 1], [9, 9]]}}\n"
      "  - {id: 2, speed: 0.2, path: {kind: loop, points: [[1, 1], [9, 1], [9, 9]]}}\n",
      "ids", {}));
  const Expectations expect{&mission};
  uavcov::UavState s = state(3, 4);
  s.pursuit = 20;
  s.observed = {observation(2, 0.3), observation(20, 0.3)};
  s.partition = {7, 3};
  std::string why;
  EXPECT_TRUE(from_wire(to_wire(StateSample{"m", 1, s}), expect, &why)) << why;
  s.uav = 7;
  EXPECT_TRUE(from_wire(to_wire(StateSample{"m", 1, s}), expect, &why)) << why;
  for (const UavId unknown : {1, 2, 4}) {
    s.uav = unknown;
    EXPECT_FALSE(from_wire(to_wire(StateSample{"m", 1, s}), expect, &why)) << unknown;
    EXPECT_EQ(why, "unknown UAV id");
  }
  s.uav = 3;
  s.observed = {observation(1, 0.3)};
  EXPECT_FALSE(from_wire(to_wire(StateSample{"m", 1, s}), expect, &why));
  EXPECT_EQ(why, "observation of an unknown target id");
}

TEST(WireConvert, AVelocityBeyondTheLimitIsDroppedAndOneWithinItKept) {
  ClockSample tick;
  tick.tick = 5;
  tick.frames = {frame(1, 5)};
  wire::Clock w = to_wire(tick);
  w.frames()[0].seen()[0].velocity_mps().x(0.6 * limits::kMaxSpeed);
  w.frames()[0].seen()[0].velocity_mps().y(-0.79 * limits::kMaxSpeed);
  std::string why;
  EXPECT_TRUE(from_wire(w, kExpect, &why)) << why;
  w.frames()[0].seen()[0].velocity_mps().y(-0.81 * limits::kMaxSpeed);
  EXPECT_FALSE(from_wire(w, kExpect, &why));
  EXPECT_EQ(why, "observation velocity is not finite or out of range");
  w.frames()[0].seen()[0].velocity_mps().x(1e300);  // its square is not finite
  w.frames()[0].seen()[0].velocity_mps().y(0.0);
  EXPECT_FALSE(from_wire(w, kExpect, &why));
}

// DdsBus's readers take every sample into the one they took the last into (dds_bus.cpp): what
// the earlier sample had must not survive in the later one, whatever shrank or grew.
TEST(WireConvert, AClockTakenIntoAnEarlierOneIsOnlyItself) {
  ClockSample big;
  big.mission_id = "a-longer-mission-id-than-fits-inline";
  big.tick = 17;
  big.time = 1.7;
  big.states = {state(1, 17), state(2, 16)};
  big.frames = {frame(1, 17), frame(2, 17)};
  big.dropped = {{"malformed: NaN", 1}};
  ClockSample small;
  small.mission_id = "m";
  small.tick = 18;
  small.time = 1.8;
  small.states = {state(2, 18)};
  small.states[0].observed.clear();
  small.states[0].partition.clear();
  small.frames = {frame(2, 18)};
  small.frames[0].seen.push_back(observation(4, 1.8));
  wire::ClockPubSubType type;
  wire::Clock taken;
  for (const ClockSample* sent : {&big, &small, &big}) {
    wire::Clock w = to_wire(*sent);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&w)());
    ASSERT_TRUE(type.serialize(&w, &payload));
    ASSERT_TRUE(type.deserialize(&payload, &taken));
    std::string why;
    const auto back = from_wire(taken, kExpect, &why);
    ASSERT_TRUE(back) << why;
    EXPECT_EQ(*back, *sent);
  }
}

TEST(WireConvert, ClockWithAStateFromTheFutureIsDropped) {
  ClockSample tick;
  tick.tick = 5;
  tick.states = {state(2, 6)};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(tick), kExpect, &why));
  EXPECT_EQ(why, "a state from the future");
}

TEST(WireConvert, ClockWithAMalformedStateIsDropped) {
  ClockSample tick;
  tick.tick = 5;
  tick.states = {state(2, 5)};
  wire::Clock w = to_wire(tick);
  w.states()[0].position_m().x(kNaN);
  std::string why;
  EXPECT_FALSE(from_wire(w, kExpect, &why));
}

TEST(WireConvert, TruthFrameMissingATargetIsDropped) {
  TruthSample frame_of{"m", 0, 0.0, {}};
  std::vector<uavcov::TargetTruth>& truth = frame_of.targets;
  for (TargetId id : {1, 2, 3, 4}) truth.push_back({id, 0, 0.0, {1.0, 2.0, 0.0}, {0.0, 0.0}});
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(frame_of), kExpect, &why));
  EXPECT_EQ(why, "not one row per target of the mission");
}

TEST(WireConvert, TruthFrameWithADuplicateTargetIsDropped) {
  TruthSample frame_of{"m", 0, 0.0, {}};
  std::vector<uavcov::TargetTruth>& truth = frame_of.targets;
  for (TargetId id : {1, 2, 3, 4, 4}) truth.push_back({id, 0, 0.0, {1.0, 2.0, 0.0}, {0.0, 0.0}});
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(frame_of), kExpect, &why));
  EXPECT_EQ(why, "two rows of one target");
}

TEST(WireConvert, TruthFrameWithNonFiniteHeightIsDropped) {
  TruthSample frame_of{"m", 0, 0.0, {}};
  std::vector<uavcov::TargetTruth>& truth = frame_of.targets;
  for (TargetId id : {1, 2, 3, 4, 5}) truth.push_back({id, 0, 0.0, {1.0, 2.0, 0.0}, {0.0, 0.0}});
  truth[2].position.z() = kInf;
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(frame_of), kExpect, &why));
  EXPECT_EQ(why, "z not finite");
}

TEST(WireConvert, BeliefOfAnUnknownObserverIsDropped) {
  const BeliefSample b{"m", {1, 3.0, {{2, 2.5, observation(2, 2.5), 9}}, {}}, {}, {}};
  std::string why;
  EXPECT_FALSE(from_wire(to_wire(b), kExpect, &why));
  EXPECT_EQ(why, "unknown observer id");
}

}  // namespace
}  // namespace uavcov::wire
