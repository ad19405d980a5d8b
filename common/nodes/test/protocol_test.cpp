// The protocol between world, UAVs and monitor, on the in-memory bus with a manual clock: the
// cases that once needed real processes in network namespaces (late joiner, duplicate id, lost
// and rejoining UAV, world restart, monitor started late) as ordinary unit tests.
#include "briefing.hpp"
#include "default_mission.hpp"
#include "memory_bus.hpp"
#include "mission_runner.hpp"
#include "monitor_node.hpp"
#include "scenario_loader.hpp"
#include "trust.hpp"
#include "uav_node.hpp"
#include "world_node.hpp"
#include "world_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace uavcov::nodes {
namespace {

// Every node's lines, kept for the failure message of a test.
class SharedLog {
 public:
  class Prefixed final : public Log {
   public:
    Prefixed(SharedLog& to, std::string prefix) : to_(to), prefix_(std::move(prefix)) {}
    void write(Level, std::string_view line) override {
      to_.lines_ << to_.time_->now() << " " << prefix_ << ": " << line << "\n";
    }

   private:
    SharedLog& to_;
    std::string prefix_;
  };

  explicit SharedLog(const Timebase& time) : time_(&time) {}
  std::string text() const { return lines_.str(); }

 private:
  const Timebase* time_;
  std::ostringstream lines_;
};

// One "process": its participant, its log and its node, destroyed node first.
struct Process {
  std::unique_ptr<bus::Bus> bus;
  std::unique_ptr<Log> log;
  std::unique_ptr<Node> node;
};

class Protocol : public ::testing::Test {
 protected:
  // Each sample takes 0.1 ms to cross: time passes while a mission flies.
  static constexpr double kLatency = 1e-4;

  Scenario fig9(double duration) {
    Scenario s = load_scenario_text(default_mission_yaml(), kDefaultMissionName);
    s.duration = duration;
    return s;
  }

  template <typename N, typename Config>
  N& spawn(const std::string& name, Config config) {
    Process& p = processes_.emplace_back();
    p.bus = bus_.join(name);
    p.log = std::make_unique<SharedLog::Prefixed>(log_, name);
    p.node = std::make_unique<N>(std::move(config), *p.bus, time_, *p.log);
    p.node->start();
    return static_cast<N&>(*p.node);
  }

  WorldNode& world(const Scenario& s, const std::string& id, TimeMode mode, double start_timeout,
                   double monitor_wait = 30.0, double barrier_timeout = WorldConfig{}.barrier_timeout) {
    WorldConfig c;
    c.scenario = s;
    c.terrain = std::make_shared<FlatTerrain>();
    c.mission_id = id;
    c.mode = mode;
    c.rate = 1.0;
    c.start_timeout = start_timeout;
    c.monitor_wait = monitor_wait;
    c.barrier_timeout = barrier_timeout;
    return spawn<WorldNode>("world " + id, std::move(c));
  }

  UavNode& uav(UavId id, double identity_check = 0.0, std::uint64_t session = 0) {
    UavConfig c;
    c.id = id;
    c.identity_check = identity_check;
    c.session = session != 0 ? session : static_cast<std::uint64_t>(id);
    return spawn<UavNode>("uav " + std::to_string(id), c);
  }

  MonitorNode& monitor(std::filesystem::path checkpoint = {}) {
    MonitorConfig c;
    c.checkpoint = std::move(checkpoint);
    return spawn<MonitorNode>("monitor", std::move(c));
  }

  // The death of a process: its node (readers and writers) goes, then its participant.
  void kill(Node& node) {
    const auto it = std::find_if(processes_.begin(), processes_.end(),
                                 [&](const Process& p) { return p.node.get() == &node; });
    ASSERT_NE(it, processes_.end());
    it->node.reset();
    processes_.erase(it);
  }

  const bus::Bus& participant_of(const Node& node) const {
    return *std::find_if(processes_.begin(), processes_.end(),
                         [&](const Process& p) { return p.node.get() == &node; })
                ->bus;
  }

  std::vector<Node*> nodes() {
    std::vector<Node*> out;
    for (Process& p : processes_) out.push_back(p.node.get());
    return out;
  }

  // Runs the nodes until `until` holds, for at most `seconds` of the manual clock.
  bool run_until(const std::function<bool()>& until, double seconds) {
    return Stepper(bus_, time_, kLatency).run(nodes(), time_.now() + seconds, until);
  }

  bool run_to_the_end(double seconds) {
    return run_until([this] {
      const auto all = nodes();
      return std::all_of(all.begin(), all.end(), [](const Node* n) { return n->done(); });
    }, seconds);
  }

  std::string trace() const { return log_.text(); }

  // A participant of ours that lies: well-formed samples, of the mission's id, from a process
  // that is not the one it claims to be (on an open bus anyone may join; on a secured one, any
  // UAV's certificate).
  bus::Bus& liar() {
    if (!liar_) liar_ = bus_.join("liar");
    return *liar_;
  }
  void lie(const StateSample& sample) {
    if (!liar_states_) liar_states_ = liar().state_writer(TimeMode::realtime, RadioDelivery::reliable);
    liar_states_->write(sample);
  }
  void lie(const ClockSample& sample) {
    if (!liar_clock_) liar_clock_ = liar().clock_writer(TimeMode::realtime);
    liar_clock_->write(sample);
  }
  void lie(const BeliefSample& sample) {
    if (!liar_beliefs_) liar_beliefs_ = liar().belief_writer();
    liar_beliefs_->write(sample);
  }
  // A state of `id` at `tick` of the mission `s`, at `where`.
  static StateSample forged(const Scenario& s, const std::string& mission, UavId id, Tick tick,
                            Vec2 where) {
    StateSample f;
    f.mission_id = mission;
    f.session = 666;
    f.state.uav = id;
    f.state.tick = tick;
    f.state.time = s.time_of(tick);
    f.state.position = where;
    return f;
  }
  std::optional<MissionReport> restarted_monitor_report(const std::string& name, TimeMode mode,
                                                       double duration, Tick dies_at,
                                                       Tick restarts_at);

  ManualTimebase time_;
  // Half the liveliness lease of the DDS QoS: every writer must assert its liveliness with that
  // margin to jitter (a UAV does kAssertionsPerLease times a lease), or a test loses it.
  bus::MemoryBus bus_{time_, 0.5 * bus::kLivelinessLease};
  SharedLog log_{time_};
  std::list<Process> processes_;
  std::unique_ptr<bus::Bus> liar_;
  std::unique_ptr<bus::Writer<StateSample>> liar_states_;
  std::unique_ptr<bus::Writer<ClockSample>> liar_clock_;
  std::unique_ptr<bus::Writer<BeliefSample>> liar_beliefs_;
};

std::vector<UavId> ids(std::initializer_list<UavId> list) { return list; }

TEST_F(Protocol, ALateJoinerIsBriefedByItsTeammatesSnapshotsAndJoinsTheTeam) {
  // GIVEN a lockstep mission flying with UAV 1 alone (UAV 2 missed the start)
  MonitorNode& m = monitor();
  UavNode& first = uav(1);
  WorldNode& w = world(fig9(60.0), "late", TimeMode::lockstep, 1.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100; }, 10.0)) << trace();
  EXPECT_EQ(w.live_uavs(), ids({1}));
  // WHEN UAV 2 starts in flight
  UavNode& late = uav(2);
  ASSERT_TRUE(run_until([&] { return late.state() == UavNode::State::flying; }, 5.0)) << trace();
  // THEN before its first step it took what UAV 1 had seen, from UAV 1's snapshot
  const Belief& belief = late.agent()->belief();
  bool briefed = false;
  for (std::size_t j = 0; j < belief.size(); ++j) briefed |= belief.entry_at(j).observer == 1;
  EXPECT_TRUE(briefed) << trace();
  ASSERT_TRUE(run_until([&] { return w.live_uavs() == ids({1, 2}); }, 5.0)) << trace();
  // AND the mission ends with both UAVs in the report, UAV 2 from its join on
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  EXPECT_EQ(w.exit_status(), 0);
  EXPECT_EQ(first.exit_status(), 0);
  EXPECT_EQ(late.exit_status(), 0);
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  ASSERT_EQ(report->uavs.size(), 2u);
  EXPECT_GT(report->uavs[1].states, 0);
  EXPECT_LT(report->uavs[1].states, report->uavs[0].states);
  EXPECT_TRUE(report->ticks_missed.empty());
}

TEST_F(Protocol, ASecondProcessFlyingATakenIdRefusesToStart) {
  // GIVEN UAV 1 flying a real-time mission
  monitor();
  UavNode& first = uav(1, 1.0, 111);
  uav(2, 1.0, 222);
  WorldNode& w = world(fig9(100.0), "dup", TimeMode::realtime, 10.0);
  ASSERT_TRUE(run_until([&] { return first.state() == UavNode::State::flying; }, 10.0)) << trace();
  // WHEN another process starts as UAV 1
  UavNode& second = uav(1, 1.0, 333);
  ASSERT_TRUE(run_until([&] { return second.done(); }, 5.0)) << trace();
  // THEN it refuses (exit 2) and the first flies on
  EXPECT_EQ(second.state(), UavNode::State::failed);
  EXPECT_EQ(second.exit_status(), 2);
  EXPECT_NE(trace().find("already flying"), std::string::npos) << trace();
  ASSERT_TRUE(run_until([&] { return w.tick() >= 50; }, 10.0)) << trace();
  EXPECT_EQ(first.state(), UavNode::State::flying);
  EXPECT_EQ(w.live_uavs(), ids({1, 2}));
}

TEST_F(Protocol, AUavCutOffIsLostAndRejoinsWhenItsLinkReturns) {
  // GIVEN a lockstep mission of two UAVs
  MonitorNode& m = monitor();
  uav(1);
  UavNode& cut = uav(2);
  WorldNode& w = world(fig9(200.0), "cut", TimeMode::lockstep, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 200; }, 10.0)) << trace();
  // WHEN UAV 2's link goes down
  const Tick cut_at = w.tick();
  bus_.set_connected(participant_of(cut), false);
  // THEN the barrier waits for it, and it leaves the team once its lease lapses
  ASSERT_TRUE(run_until([&] { return w.live_uavs() == ids({1}); }, 5.0)) << trace();
  const Tick lost_at = w.tick();
  EXPECT_LE(lost_at, cut_at + 1);
  ASSERT_TRUE(run_until([&] { return w.tick() >= lost_at + 100; }, 5.0)) << trace();
  // WHEN the link comes back, THEN the world hears the UAV again and takes it back into the team
  bus_.set_connected(participant_of(cut), true);
  ASSERT_TRUE(run_until([&] { return w.live_uavs() == ids({1, 2}); }, 5.0)) << trace();
  const Tick back_at = w.tick();
  ASSERT_TRUE(run_until([&] { return cut.agent()->state().tick > back_at; }, 5.0)) << trace();
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_TRUE(report->ticks_missed.empty());
}

TEST_F(Protocol, SightingsOfStatesSkippedAtABarrierTimeoutRideOnceWithTheNextRelayedState) {
  // GIVEN a lockstep mission of two UAVs whose barrier goes on without a silent UAV after 20 ms,
  // and a participant that hears every state and clock
  const Scenario s = fig9(100.0);
  std::map<Tick, std::vector<Observation>> sent;  // UAV 2's sightings, by the tick of its state
  struct Relayed {
    Tick tick;
    std::vector<Observation> observed;
  };
  std::vector<Relayed> relayed;  // UAV 2's states as the clocks carried them, in tick order
  Tick last_clock = -1;
  bool sees = false;  // UAV 2's newest frame has a target in it
  const std::unique_ptr<bus::Bus> spy = bus_.join("spy");
  const auto states = spy->read_states(
      {}, [&](const std::shared_ptr<const StateSample>& sample, bus::WriterId) {
        if (sample->state.uav == 2) sent[sample->state.tick] = sample->state.observed;
      },
      [](bus::WriterId) {});
  const auto clocks = spy->read_clock({}, [&](const std::shared_ptr<const ClockSample>& c, bus::WriterId) {
    if (c->tick <= last_clock) return;
    last_clock = c->tick;
    for (const UavState& st : c->states) {
      if (st.uav == 2) relayed.push_back({st.tick, st.observed});
    }
    for (const CameraFrame& f : c->frames) {
      if (f.uav == 2) sees = !f.seen.empty();
    }
  });
  MonitorNode& m = monitor();
  uav(1);
  UavNode& cut = uav(2);
  WorldNode& w = world(s, "skip", TimeMode::lockstep, 5.0, 30.0, 0.02);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100 && sees; }, 20.0)) << trace();
  // WHEN UAV 2's link is down for 0.2 s, well inside its lease, while it sees a target
  bus_.set_connected(participant_of(cut), false);
  run_until([] { return false; }, 0.2);
  ASSERT_EQ(w.live_uavs(), ids({1, 2})) << trace();
  bus_.set_connected(participant_of(cut), true);
  ASSERT_TRUE(run_to_the_end(120.0)) << trace();
  // THEN the world went on without it, and one relayed state stood for several of UAV 2's
  EXPECT_GT(w.barrier_timeouts(), 0);
  EXPECT_TRUE(w.dropped().empty()) << trace();
  ASSERT_FALSE(relayed.empty());
  std::size_t rode_along = 0;  // sightings relayed with a state newer than their own
  const double dt = s.time_of(1) - s.time_of(0);
  for (const Relayed& r : relayed) {
    for (const Observation& o : r.observed) rode_along += o.time < s.time_of(r.tick) - 1.5 * dt;
  }
  EXPECT_GT(rode_along, 0u) << "no skipped state carried a sighting: the case was not made";
  // AND every sighting UAV 2 sent, up to the last state relayed, was relayed once, in order
  std::vector<Observation> expected;
  for (const auto& [tick, observed] : sent) {
    if (tick > relayed.back().tick) break;
    expected.insert(expected.end(), observed.begin(), observed.end());
  }
  std::vector<Observation> got;
  for (const Relayed& r : relayed) got.insert(got.end(), r.observed.begin(), r.observed.end());
  EXPECT_EQ(got, expected);
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_TRUE(report->end.complete);
}

TEST_F(Protocol, AUavWhoseProcessDiesLeavesTheTeamAndTheOthersFinish) {
  // GIVEN a lockstep mission of two UAVs
  MonitorNode& m = monitor();
  UavNode& survivor = uav(1);
  UavNode& doomed = uav(2);
  WorldNode& w = world(fig9(100.0), "death", TimeMode::lockstep, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100; }, 10.0)) << trace();
  // WHEN UAV 2's process dies
  kill(doomed);
  // THEN the world drops it at once (its writer is gone) and flies the mission to its end
  ASSERT_TRUE(run_until([&] { return w.live_uavs() == ids({1}); }, 1.0)) << trace();
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  EXPECT_EQ(w.exit_status(), 0);
  EXPECT_EQ(survivor.exit_status(), 0);
  EXPECT_TRUE(survivor.flew_to_the_end());
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_DOUBLE_EQ(report->observed_to, 100.0);
  // AND the report names the UAV lost, when, and that it never came back
  EXPECT_TRUE(report->end.complete);
  ASSERT_EQ(report->team_changes.size(), 1u);
  EXPECT_EQ(report->team_changes[0].uav, 2);
  EXPECT_GE(report->team_changes[0].left, 10.0);
  EXPECT_LE(report->team_changes[0].left, 10.2);
  EXPECT_FALSE(report->team_changes[0].back);
}

TEST_F(Protocol, UnderALinkModelALockstepUavThatDiesLeavesThePartitionAtOnce) {
  // GIVEN a lockstep mission of two UAVs whose link model trusts a silent teammate's last state
  // for a minute (a lost state is not a dead UAV)
  Scenario s = fig9(100.0);
  s.comm.enabled = true;
  s.comm.max_age = 60.0;
  monitor();
  UavNode& survivor = uav(1);
  UavNode& doomed = uav(2);
  WorldNode& w = world(s, "death-comm", TimeMode::lockstep, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100; }, 10.0)) << trace();
  ASSERT_TRUE(survivor.inbox()->holds(2));
  // WHEN UAV 2's process dies and the world drops it
  kill(doomed);
  ASSERT_TRUE(run_until([&] { return w.live_uavs() == ids({1}); }, 1.0)) << trace();
  const Tick dropped_at = w.tick();
  // THEN UAV 1 lets it go with the next clock that lacks it, not a minute later
  ASSERT_TRUE(run_until([&] { return !survivor.inbox()->holds(2); }, 1.0)) << trace();
  EXPECT_LE(survivor.agent()->state().tick, dropped_at + 5);  // not 600 ticks later
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  EXPECT_TRUE(survivor.flew_to_the_end());
}

TEST_F(Protocol, ARestartedWorldIsANewMissionAndTheTeamIsRebriefedFromTickZero) {
  // GIVEN a real-time mission flying
  UavNode& a = uav(1);
  UavNode& b = uav(2);
  WorldNode& old_world = world(fig9(300.0), "first", TimeMode::realtime, 5.0);
  ASSERT_TRUE(run_until([&] { return old_world.tick() >= 100; }, 30.0)) << trace();
  ASSERT_EQ(a.state(), UavNode::State::flying);
  // WHEN the world process dies, THEN the UAVs hold once its clock is silent
  kill(old_world);
  ASSERT_TRUE(run_until([&] {
    return a.state() == UavNode::State::holding && b.state() == UavNode::State::holding;
  }, 5.0)) << trace();
  // WHEN a world starts again, THEN both fly its mission from tick 0
  WorldNode& new_world = world(fig9(300.0), "second", TimeMode::realtime, 5.0);
  ASSERT_TRUE(run_until([&] {
    return new_world.tick() >= 20 && a.state() == UavNode::State::flying &&
           b.state() == UavNode::State::flying;
  }, 30.0)) << trace();
  EXPECT_EQ(a.mission()->mission_id, "second");
  EXPECT_EQ(b.mission()->mission_id, "second");
  EXPECT_LE(a.agent()->state().tick, new_world.tick() + 1);
  EXPECT_EQ(new_world.live_uavs(), ids({1, 2}));
}

TEST_F(Protocol, InRealTimeTheLinkModelAppliesOnReceiptAndTheLinksAreMeasured) {
  // GIVEN a real-time mission whose scenario loses 30 % of what UAVs send each other
  Scenario s = fig9(100.0);
  s.comm.enabled = true;
  s.comm.loss = 0.3;
  MonitorNode& m = monitor();
  uav(1);
  uav(2);
  world(s, "lossy", TimeMode::realtime, 5.0);
  // WHEN it flies to the end
  ASSERT_TRUE(run_to_the_end(200.0)) << trace();
  // THEN the monitor's links table has both directed links at about 70 % delivered (about 1000
  // states each: a standard error of 0.015)
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  ASSERT_EQ(report->links.size(), 2u);
  for (const LinkReport& l : report->links) {
    EXPECT_NEAR(l.delivery_ratio, 0.7, 0.06) << l.from << " -> " << l.to;
    EXPECT_GT(l.sent, 900);
  }
}

TEST_F(Protocol, InRealTimeATeammateWhoseStatesTheLinkModelLosesIsNotTakenForSilent) {
  // GIVEN a real-time mission whose link model loses 99 % of what UAVs send each other and
  // trusts a teammate's last delivered state for a minute
  Scenario s = fig9(300.0);
  s.comm.enabled = true;
  s.comm.loss = 0.99;
  s.comm.max_age = 60.0;
  monitor();
  UavNode& a = uav(1);
  uav(2);
  world(s, "lossy-99", TimeMode::realtime, 5.0);
  ASSERT_TRUE(run_until([&] { return a.inbox() != nullptr && a.inbox()->holds(2); }, 30.0))
      << trace();
  // WHEN it flies on, with gaps of well over 1.5 leases between delivered states
  // THEN UAV 2 stays in UAV 1's team: its process is alive, only the modelled radio lost it
  EXPECT_FALSE(run_until([&] { return !a.inbox()->holds(2); }, 20.0)) << trace();
}

TEST_F(Protocol, ALockstepWorldWaitsForAMonitorSoThatTheReportCoversTickZero) {
  // GIVEN a lockstep world and its team, and no monitor yet
  uav(1);
  uav(2);
  WorldNode& w = world(fig9(50.0), "wait", TimeMode::lockstep, 5.0, 30.0);
  ASSERT_FALSE(run_until([&] { return w.tick() >= 0; }, 10.0));
  EXPECT_EQ(w.state(), WorldNode::State::waiting_for_monitor);
  // (the UAVs waiting for their first clock kept their liveliness all along)
  EXPECT_EQ(w.live_uavs(), ids({1, 2})) << trace();
  EXPECT_EQ(trace().find("lost"), std::string::npos) << trace();
  // WHEN a monitor starts, THEN the mission flies and the report has every tick
  MonitorNode& m = monitor();
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->observed_from, 0.0);
  EXPECT_EQ(report->ticks_recorded, 501);
  EXPECT_TRUE(report->ticks_missed.empty());
}

TEST_F(Protocol, AMonitorStartedLateReportsFromWhereItJoined) {
  // GIVEN a real-time mission flying without a monitor
  uav(1);
  uav(2);
  WorldNode& w = world(fig9(100.0), "late-monitor", TimeMode::realtime, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 300; }, 60.0)) << trace();
  // WHEN a monitor starts, THEN its report covers the rest of the mission (and the short history
  // the clock keeps for late readers), and says so
  const Tick joined = w.tick();
  MonitorNode& m = monitor();
  ASSERT_TRUE(run_to_the_end(120.0)) << trace();
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_GE(report->observed_from, 0.1 * static_cast<double>(joined + 1 - bus::kLockstepWindow));
  EXPECT_LE(report->observed_from, 0.1 * static_cast<double>(joined));
  EXPECT_DOUBLE_EQ(report->observed_to, 100.0);
  EXPECT_TRUE(report->ticks_missed.empty());
  EXPECT_NE(trace().find("joined late"), std::string::npos);
}

TEST_F(Protocol, AMonitorHearingLiveTicksBeforeTheHistoryRecordsFromTheOldest) {
  // GIVEN a monitor briefed on a real-time mission (written here by hand, as a world would)
  MonitorNode& m = monitor();
  const auto hand = bus_.join("hand-made world");
  const auto mission = hand->mission_writer();
  const auto terrain = hand->terrain_writer();
  const auto clock = hand->clock_writer(TimeMode::realtime);
  const auto truth = hand->truth_writer(TimeMode::realtime);
  const Scenario s = fig9(1.0);
  const auto ground = std::make_shared<FlatTerrain>();
  const WorldSim sim(s, ground);
  mission->write(MissionSample{"hand", TimeMode::realtime, 1.0, as_briefed(make_mission(s), "hand")});
  terrain->write(TerrainSample{"hand", TerrainKind::flat, ground});
  const auto tick = [&](Tick k, bool finished) {
    ClockSample c;
    c.mission_id = "hand";
    c.tick = k;
    c.time = s.time_of(k);
    c.finished = finished;
    clock->write(c);
    truth->write(TruthSample{"hand", k, s.time_of(k), sim.truth(k)});
  };
  ASSERT_TRUE(run_until([&] { return m.state() == MonitorNode::State::recording; }, 1.0));
  // WHEN a live tick arrives before the history of the ticks before it
  tick(8, false);
  bus_.deliver();
  for (Tick k = 0; k < 8; ++k) tick(k, false);
  tick(9, false);
  tick(10, true);
  // THEN the report starts at the oldest tick and misses none
  ASSERT_TRUE(run_until([&] { return m.done(); }, 10.0)) << trace();
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->observed_from, 0.0);
  EXPECT_EQ(report->ticks_recorded, 11);
  EXPECT_TRUE(report->ticks_missed.empty());
}

TEST_F(Protocol, AUavOutsideTheRosterStopsWithUsageStatus) {
  world(fig9(50.0), "roster", TimeMode::lockstep, 5.0);
  UavNode& stranger = uav(7);
  ASSERT_TRUE(run_until([&] { return stranger.done(); }, 1.0)) << trace();
  EXPECT_EQ(stranger.exit_status(), 2);
  EXPECT_NE(trace().find("not in the roster"), std::string::npos) << trace();
}

TEST_F(Protocol, NobodyComingFailsTheWorldAfterItsStartTimeout) {
  WorldNode& w = world(fig9(50.0), "alone", TimeMode::lockstep, 3.0);
  ASSERT_TRUE(run_until([&] { return w.done(); }, 10.0)) << trace();
  EXPECT_EQ(w.state(), WorldNode::State::failed);
  EXPECT_EQ(w.exit_status(), 1);
  EXPECT_GE(time_.now(), 3.0);
}


std::int64_t count_of(const std::map<std::string, std::int64_t>& counts, const char* why) {
  const auto it = counts.find(why);
  return it == counts.end() ? 0 : it->second;
}

TEST_F(Protocol, StatesAndBeliefsFromTheFutureAreDroppedCountedAndNeverDisplaceTheTeam) {
  // GIVEN a real-time mission flying with UAV 1 (UAV 2 is late)
  const Scenario s = fig9(60.0);
  MonitorNode& m = monitor();
  UavNode& first = uav(1);
  WorldNode& w = world(s, "future", TimeMode::realtime, 1.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 50; }, 20.0)) << trace();
  // WHEN a participant writes UAV 2's state at the mission's last tick, from its start pose, and
  // a belief of UAV 2 whose every target was seen at the mission's end
  lie(forged(s, "future", 2, s.tick_count(), s.uavs[1].position));
  BeliefSample belief;
  belief.mission_id = "future";
  belief.snapshot.uav = 2;
  belief.snapshot.time = s.duration;
  for (const TargetSpec& t : s.targets) {
    TargetBeliefEntry e;
    e.target = t.id;
    e.last_seen = s.duration;
    e.measurement.target = t.id;
    e.measurement.time = s.duration;
    e.measurement.position = Vec2(50.0, 50.0);
    e.observer = 2;
    belief.snapshot.targets.push_back(e);
  }
  lie(belief);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 60; }, 5.0)) << trace();
  // THEN the world and UAV 1 drop and count them, and UAV 2 is not in the team
  EXPECT_EQ(count_of(w.dropped(), reason::kTickAhead), 1) << trace();
  EXPECT_EQ(count_of(first.dropped(), reason::kTickAhead), 1) << trace();
  EXPECT_EQ(count_of(first.dropped(), reason::kBeliefAhead), 1) << trace();
  EXPECT_EQ(w.live_uavs(), ids({1}));
  EXPECT_TRUE(first.teammates().empty());
  // AND the true UAV 2, starting now, is taken into the team by both (the lie bound nothing)
  UavNode& late = uav(2);
  ASSERT_TRUE(run_until([&] {
    return w.live_uavs() == ids({1, 2}) && first.teammates() == ids({2});
  }, 10.0)) << trace();
  ASSERT_TRUE(run_to_the_end(120.0)) << trace();
  EXPECT_EQ(late.exit_status(), 0);
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_TRUE(report->end.complete);
  EXPECT_EQ(report->dropped.at("world").at(reason::kTickAhead), 1);
  EXPECT_EQ(report->dropped.at("uav1").at(reason::kTickAhead), 1);
}

TEST_F(Protocol, PosesOutsideTheRegionOrBeyondReachAreDroppedAndCounted) {
  // GIVEN a real-time mission flying with UAV 1 alone
  const Scenario s = fig9(60.0);
  UavNode& first = uav(1);
  WorldNode& w = world(s, "poses", TimeMode::realtime, 1.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 50; }, 20.0)) << trace();
  // WHEN a participant writes UAV 2 far outside the region, then inside it but farther from
  // UAV 2's start than vmax flies in the time since tick 0 (the region's other corner)
  lie(forged(s, "poses", 2, w.tick(), Vec2(5000.0, 5000.0)));
  ASSERT_TRUE(run_until([&] { return count_of(w.dropped(), reason::kOutsideRegion) > 0; }, 1.0))
      << trace();
  lie(forged(s, "poses", 2, w.tick(), Vec2(1.0, 1.0)));
  ASSERT_TRUE(run_until([&] { return count_of(w.dropped(), reason::kBeyondReach) > 0; }, 1.0))
      << trace();
  // THEN neither pose reached the team: both receivers dropped and counted each
  ASSERT_TRUE(run_until([&] { return w.tick() >= 60; }, 5.0)) << trace();
  EXPECT_EQ(count_of(w.dropped(), reason::kOutsideRegion), 1);
  EXPECT_EQ(count_of(w.dropped(), reason::kBeyondReach), 1);
  EXPECT_EQ(count_of(first.dropped(), reason::kOutsideRegion), 1);
  EXPECT_EQ(count_of(first.dropped(), reason::kBeyondReach), 1);
  EXPECT_EQ(w.live_uavs(), ids({1}));
  EXPECT_TRUE(first.teammates().empty());
}

TEST_F(Protocol, AFlyingUavsIdIsHeldByItsProcessAndAnotherWriterIsDropped) {
  // GIVEN a real-time mission of two UAVs
  const Scenario s = fig9(60.0);
  UavNode& first = uav(1);
  UavNode& second = uav(2);
  WorldNode& w = world(s, "bound", TimeMode::realtime, 5.0);
  ASSERT_TRUE(run_until([&] {
    return w.tick() >= 50 && first.teammates() == ids({2});
  }, 20.0)) << trace();
  // WHEN a participant writes UAV 2's state where UAV 1 is (a pose made to stop it)
  lie(forged(s, "bound", 2, w.tick(), first.agent()->state().position));
  ASSERT_TRUE(run_until([&] { return w.tick() >= 60; }, 5.0)) << trace();
  // THEN the world and UAV 1 drop it (the id is UAV 2's process's), and UAV 2 raises a fault
  EXPECT_EQ(count_of(w.dropped(), reason::kAnotherWriter), 1) << trace();
  EXPECT_EQ(count_of(first.dropped(), reason::kAnotherWriter), 1) << trace();
  EXPECT_EQ(count_of(second.faults(), fault::kIdInUse), 1) << trace();
  EXPECT_EQ(w.live_uavs(), ids({1, 2}));
}

TEST_F(Protocol, StatesOfIdsOutsideTheRosterAreCountedAndTheRosterStartsTheMission) {
  // GIVEN states of 40 ids outside the roster, written before anyone is up
  const Scenario s = fig9(20.0);
  for (UavId id = 50; id < 90; ++id) lie(forged(s, "strangers", id, 0, Vec2(10.0, 10.0)));
  // WHEN the roster's UAVs and the world start
  MonitorNode& m = monitor();
  uav(1);
  uav(2);
  WorldNode& w = world(s, "strangers", TimeMode::lockstep, 30.0);
  // THEN the mission starts with the roster, long before the start timeout
  ASSERT_TRUE(run_until([&] { return w.tick() >= 0; }, 5.0)) << trace();
  EXPECT_EQ(w.live_uavs(), ids({1, 2}));
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  // AND every stranger's state was counted (durable: the world read them when it started)
  EXPECT_EQ(count_of(w.dropped(), reason::kOutsideRoster), 40) << trace();
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->dropped.at("world").at(reason::kOutsideRoster), 40);
}

TEST_F(Protocol, ReadersKeepRoomForStrangersBeyondTheRoster) {
  MissionSample mission;
  mission.mission = make_mission(fig9(20.0));
  const bus::ReaderOptions options = reader_options(mission);
  EXPECT_GE(options.uavs, 2 + 16);
  EXPECT_GE(options.targets, 5 + 16);
  EXPECT_EQ(options.mission, &mission.mission);
}

TEST_F(Protocol, AFinishedClockFromAnyoneButTheWorldIsIgnored) {
  // GIVEN a lockstep mission of two UAVs
  const Scenario s = fig9(50.0);
  MonitorNode& m = monitor();
  UavNode& a = uav(1);
  UavNode& b = uav(2);
  WorldNode& w = world(s, "forged-end", TimeMode::lockstep, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100; }, 10.0)) << trace();
  // WHEN another participant writes the mission's clock saying it is finished
  ClockSample end;
  end.mission_id = "forged-end";
  end.tick = w.tick() + 1;
  end.time = s.time_of(end.tick);
  end.finished = true;
  lie(end);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 120; }, 5.0)) << trace();
  // THEN the UAVs fly on, and they and the monitor count the forged clock
  EXPECT_EQ(a.state(), UavNode::State::flying);
  EXPECT_EQ(b.state(), UavNode::State::flying);
  EXPECT_EQ(count_of(a.dropped(), reason::kForeignWorld), 1);
  EXPECT_EQ(count_of(b.dropped(), reason::kForeignWorld), 1);
  // AND the mission flies to its end, and the report says so
  ASSERT_TRUE(run_to_the_end(60.0)) << trace();
  EXPECT_TRUE(a.flew_to_the_end());
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_TRUE(report->end.complete);
  EXPECT_EQ(report->end.by, "world");
  EXPECT_DOUBLE_EQ(report->observed_to, 50.0);
  EXPECT_EQ(report->dropped.at("monitor").at(reason::kForeignWorld), 1);
}

TEST_F(Protocol, AMissionCutShortSaysSoInItsReport) {
  // GIVEN a lockstep mission flying
  MonitorNode& m = monitor();
  uav(1);
  uav(2);
  WorldNode& w = world(fig9(50.0), "cut-short", TimeMode::lockstep, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100; }, 10.0)) << trace();
  // WHEN the world is stopped before the mission's last tick
  w.stop();
  ASSERT_TRUE(run_until([&] { return m.done(); }, 10.0)) << trace();
  // THEN the report says the mission was cut short, by the world
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_FALSE(report->end.complete);
  EXPECT_EQ(report->end.by, "world_stopped");
  EXPECT_LT(report->observed_to, 50.0);
}

TEST_F(Protocol, AMonitorStoppedBeforeTheWorldsEndSaysSoInItsReport) {
  MonitorNode& m = monitor();
  uav(1);
  uav(2);
  WorldNode& w = world(fig9(50.0), "monitor-stopped", TimeMode::lockstep, 5.0);
  ASSERT_TRUE(run_until([&] { return w.tick() >= 100; }, 10.0)) << trace();
  m.stop();
  const auto report = m.report(0.0);
  ASSERT_TRUE(report);
  EXPECT_FALSE(report->end.complete);
  EXPECT_EQ(report->end.by, "monitor_stopped");
}

// A fig9 mission of `duration` s whose monitor writes its statistics to a checkpoint as it goes;
// its process dies at tick `dies_at` (no report written) and another monitor starts on the
// same file at tick `restarts_at`. The second monitor's report once the mission has ended.
std::optional<MissionReport> Protocol::restarted_monitor_report(const std::string& name, TimeMode mode,
                                                                double duration, Tick dies_at,
                                                                Tick restarts_at) {
  const std::filesystem::path folder = ::testing::TempDir() + "uavcov-" + name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / kCheckpointFile;
  MonitorNode& first = monitor(file);
  uav(1);
  uav(2);
  WorldNode& w = world(fig9(duration), name, mode, 5.0);
  // Bounds of the manual clock: ten times the mission time each stretch needs.
  const double dt = 0.1;
  if (!run_until([&] { return w.tick() >= dies_at; }, 10.0 * dt * static_cast<double>(dies_at))) return {};
  kill(first);
  if (!run_until([&] { return w.tick() >= restarts_at; },
                 10.0 * dt * static_cast<double>(restarts_at - dies_at))) {
    return {};
  }
  MonitorNode& second = monitor(file);
  if (!run_to_the_end(2.0 * duration + 20.0)) return {};
  auto report = second.report(0.0);
  std::filesystem::remove_all(folder);
  return report;
}

TEST_F(Protocol, AMonitorRestartedAfterACrashMergesWithItsCheckpoint) {
  // GIVEN a lockstep mission whose monitor writes its statistics as it goes
  // WHEN the monitor's process dies at tick 300 and another starts on the same file at 350
  const auto report = restarted_monitor_report("checkpoint", TimeMode::lockstep, 50.0, 300, 350);
  // THEN its report covers the mission from tick 0: what the first one committed, then its own
  ASSERT_TRUE(report) << trace();
  EXPECT_EQ(report->observed_from, 0.0);
  EXPECT_DOUBLE_EQ(report->observed_to, 50.0);
  EXPECT_NE(trace().find("resumed from the checkpoint"), std::string::npos) << trace();
  // (at most the ticks since the first monitor's last commit, 64, and those the world flew
  // before the second matched, are missing)
  EXPECT_GE(report->ticks_recorded + static_cast<std::int64_t>(report->ticks_missed.size()), 501 - 64 - 50 - 32);
  EXPECT_GE(report->ticks_recorded, 300);
}

TEST_F(Protocol, AMonitorRestartedInRealTimeSaysSoAndExpectsOnlyTheStatesItCouldHear) {
  // GIVEN a real-time mission on a lossless bus whose monitor writes its statistics as it goes
  // WHEN the monitor's process dies at tick 200, the mission flies on 10 s, and another starts
  // on the file
  const auto report = restarted_monitor_report("checkpoint-rt", TimeMode::realtime, 60.0, 200, 300);
  ASSERT_TRUE(report) << trace();
  // THEN the report covers the mission from tick 0, says that it was restarted, and names what
  // it lost: one stretch, ending where the second monitor's clock history began
  EXPECT_EQ(report->observed_from, 0.0);
  EXPECT_DOUBLE_EQ(report->observed_to, 60.0);
  EXPECT_EQ(report->counters.at("monitor_restarts"), 1.0);
  ASSERT_FALSE(report->ticks_missed.empty());
  EXPECT_EQ(report->ticks_missed.back() - report->ticks_missed.front() + 1,
            static_cast<Tick>(report->ticks_missed.size())) << "not one stretch";
  EXPECT_LE(report->ticks_missed.front(), 200 + 1);
  EXPECT_GE(report->ticks_missed.back(), 300 - bus::kLockstepWindow - 1);
  EXPECT_EQ(report->ticks_recorded + static_cast<Tick>(report->ticks_missed.size()), 601);
  // and, on a lossless bus, every state it expected it received: none of the states flown while
  // no monitor listened is counted as expected, nor is any counted twice
  for (const auto& [topic, account] : report->topics) {
    if (topic == "team_belief") continue;
    EXPECT_EQ(account.received, account.expected) << topic;
  }
}

}  // namespace
}  // namespace uavcov::nodes
