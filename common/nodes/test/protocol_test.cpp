// The protocol between world, UAVs and monitor, on the in-memory bus with a manual clock: the
// cases that once needed real processes in network namespaces (late joiner, duplicate id, lost
// and rejoining UAV, world restart, monitor started late) as ordinary unit tests.
#include "briefing.hpp"
#include "default_mission.hpp"
#include "memory_bus.hpp"
#include "mission_runner.hpp"
#include "monitor_node.hpp"
#include "scenario_loader.hpp"
#include "uav_node.hpp"
#include "world_node.hpp"
#include "world_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <list>
#include <memory>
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
                   double monitor_wait = 30.0) {
    WorldConfig c;
    c.scenario = s;
    c.terrain = std::make_shared<FlatTerrain>();
    c.mission_id = id;
    c.mode = mode;
    c.rate = 1.0;
    c.start_timeout = start_timeout;
    c.monitor_wait = monitor_wait;
    return spawn<WorldNode>("world " + id, std::move(c));
  }

  UavNode& uav(UavId id, double identity_check = 0.0, std::uint64_t session = 0) {
    UavConfig c;
    c.id = id;
    c.identity_check = identity_check;
    c.session = session != 0 ? session : static_cast<std::uint64_t>(id);
    return spawn<UavNode>("uav " + std::to_string(id), c);
  }

  MonitorNode& monitor() { return spawn<MonitorNode>("monitor", MonitorConfig{}); }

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

  ManualTimebase time_;
  // Half the liveliness lease of the DDS QoS: every writer must assert its liveliness with that
  // margin to jitter (a UAV does every quarter lease), or a test loses it.
  bus::MemoryBus bus_{time_, 0.5 * bus::kLivelinessLease};
  SharedLog log_{time_};
  std::list<Process> processes_;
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

}  // namespace
}  // namespace uavcov::nodes
