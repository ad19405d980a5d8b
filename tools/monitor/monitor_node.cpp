#include "monitor_node.hpp"

#include "dds_time.hpp"
#include "mission_report.hpp"
#include "mission_runner.hpp"
#include "qos.hpp"
#include "report_files.hpp"
#include "terrain_wire.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"
#include "wire_convert.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

namespace uavcov::monitor {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using wire::TimeMode;
using wire::seconds_since;
using wire::to_duration;

namespace {

// A tick still incomplete when this many later ticks are complete, and after this long, is given
// up as missed. Both are needed: at start-up a late-matched writer's history (a UAV's tick-0
// state) can arrive after many later ticks from the other writers.
constexpr Tick kGiveUpAfter = 2 * wire::kLockstepWindow;
constexpr double kGiveUpSeconds = 1.0;

}  // namespace

struct MonitorNode::Impl {
  struct TickClock {
    std::vector<UavState> used;  // the states the world used at this tick
    bool finished = false;
    std::uint64_t barrier_timeouts = 0;
    Clock::time_point seen = Clock::now();
  };

  MonitorConfig cfg;
  wire::StopSignal& stop;
  wire::Bus bus;
  dds::DataReader* mission_reader = nullptr;
  dds::DataReader* terrain_reader = nullptr;
  dds::DataReader* clock_reader = nullptr;
  dds::DataReader* truth_reader = nullptr;
  dds::DataReader* state_reader = nullptr;
  dds::DataReader* belief_reader = nullptr;

  std::optional<Mission> mission;
  wire::MissionRuntime runtime;
  std::shared_ptr<const Terrain> terrain;
  std::optional<MissionRecorder> recorder;
  std::map<Tick, TickClock> clocks;
  std::map<Tick, std::vector<TargetTruth>> truth;
  std::optional<Tick> next_tick;
  std::optional<Tick> first_recorded;
  Tick last_recorded = -1;
  std::optional<Tick> finished_at;
  Clock::time_point finished_seen;
  std::uint64_t barrier_timeouts = 0;
  std::map<std::string, TopicAccount> topics;
  std::map<UavId, double> last_belief_time;
  std::map<UavId, Tick> last_counted_state;
  double worst_state_age = 0.0;
  Clock::time_point started = Clock::now();
  Clock::time_point last_progress = Clock::now();
  Tick progress_tick = 0;
  bool tty = isatty(STDERR_FILENO) != 0;

  Impl(MonitorConfig c, wire::StopSignal& s) : cfg(std::move(c)), stop(s), bus(cfg.bus) {
    using namespace wire::topics;
    mission_reader = bus.reader(bus.topic<wire::MissionPubSubType>(kMission),
                                wire::mission_reader_qos(), &stop.doorbell());
    terrain_reader = bus.reader(bus.topic<wire::TerrainGridPubSubType>(kTerrain),
                                wire::terrain_reader_qos(), &stop.doorbell());
  }

  void say(const std::string& line) {
    if (cfg.quiet) return;
    if (tty) std::cerr << "\r\033[K";
    std::cerr << "monitor: " << line << std::endl;
  }

  void wait(double seconds) { stop.doorbell().wait(seconds); }

  bool receive_mission() {
    say("waiting for the mission");
    std::optional<wire::Mission> m;
    std::optional<wire::TerrainGrid> grid;
    while (!stop.requested()) {
      wire::Mission sample;
      dds::SampleInfo info;
      while (mission_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) m = sample;
      }
      wire::TerrainGrid g;
      while (terrain_reader->take_next_sample(&g, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) grid = g;
      }
      if (m && grid && grid->mission_id() == m->mission_id()) break;
      wait(0.5);
    }
    if (stop.requested()) return false;
    std::string why;
    auto parsed = wire::from_wire(*m, &runtime, &why);
    if (!parsed) {
      say("dropped a malformed mission: " + why);
      return receive_mission();
    }
    terrain = wire::terrain_from_wire(*grid, &why);
    if (!terrain) {
      say("dropped a malformed terrain: " + why);
      return receive_mission();
    }
    mission = std::move(*parsed);
    if (cfg.out.empty()) cfg.out = std::filesystem::path("runs") / runtime.mission_id;
    say("mission " + runtime.mission_id + " (" + mission->scenario.name + ", " +
        (runtime.mode == TimeMode::lockstep ? "lockstep" : "real time") + "), report in " +
        cfg.out.string());
    create_readers();
    return true;
  }

  void create_readers() {
    using namespace wire::topics;
    const wire::QosSizing sizing{static_cast<std::int32_t>(mission->scenario.uavs.size()),
                                 static_cast<std::int32_t>(mission->scenario.targets.size())};
    auto* bell = &stop.doorbell();
    clock_reader = bus.reader(bus.topic<wire::ClockPubSubType>(kClock),
                              wire::clock_reader_qos(runtime.mode), bell);
    belief_reader = bus.reader(bus.topic<wire::BeliefSnapshotPubSubType>(kTeamBelief),
                               wire::belief_reader_qos(sizing), bell);
    if (runtime.mode == TimeMode::realtime) {
      // Only to count what the UAVs publish: the states the world used come inside the clock.
      state_reader = bus.reader(bus.topic<wire::UavStatePubSubType>(kUavState),
                                wire::monitor_state_reader_qos(sizing), bell);
    }
    // Last: a lockstep world starts flying when it sees this reader.
    truth_reader = bus.reader(bus.topic<wire::TruthFramePubSubType>(kTargetTruth),
                              wire::truth_reader_qos(runtime.mode), bell);
  }

  template <typename Wire, typename Convert>
  void drain(dds::DataReader* reader, const char* topic, Convert&& accept) {
    Wire sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || sample.mission_id() != runtime.mission_id) continue;
      if (!accept(sample)) ++topics[topic].dropped_malformed;
    }
  }

  void drain_all() {
    const wire::Expectations expect{&*mission};
    drain<wire::Clock>(clock_reader, "clock", [&](const wire::Clock& w) {
      std::string why;
      auto c = wire::from_wire(w, expect, &why);
      if (!c) return false;
      TickClock& tc = clocks[c->tick];
      tc.used = std::move(c->states);
      tc.finished = c->finished;
      tc.barrier_timeouts = c->barrier_timeouts;
      barrier_timeouts = std::max(barrier_timeouts, c->barrier_timeouts);
      if (c->finished && !finished_at) {
        finished_at = c->tick;
        finished_seen = Clock::now();
      }
      ++topics["clock"].received;
      return true;
    });
    drain<wire::TruthFrame>(truth_reader, "target_truth", [&](const wire::TruthFrame& w) {
      std::string why;
      auto rows = wire::from_wire(w, expect, &why);
      if (!rows) return false;
      truth[static_cast<Tick>(w.tick())] = std::move(*rows);
      ++topics["target_truth"].received;
      return true;
    });
    if (state_reader != nullptr) {
      drain<wire::UavState>(state_reader, "uav_state", [&](const wire::UavState& w) {
        std::string why;
        auto s = wire::from_wire(w, expect, &why);
        if (!s) return false;
        ++topics["uav_state"].received;
        ++topics["uav_state/uav" + std::to_string(s->uav)].received;
        return true;
      });
    }
    drain<wire::BeliefSnapshot>(belief_reader, "team_belief", [&](const wire::BeliefSnapshot& w) {
      std::string why;
      auto b = wire::from_wire(w, expect, &why);
      if (!b) return false;
      ++topics["team_belief"].received;
      last_belief_time[b->uav] = std::max(last_belief_time[b->uav], b->time);
      return true;
    });
  }

  // The tick's data, when complete: the clock (with the states the world used) and the truth.
  std::optional<std::vector<UavState>> complete(Tick k) const {
    const auto clock = clocks.find(k);
    if (clock == clocks.end() || truth.find(k) == truth.end()) return std::nullopt;
    return clock->second.used;
  }

  void record(Tick k, const std::vector<UavState>& used) {
    const std::vector<TargetTruth>& rows = truth[k];
    if (!recorder) {
      recorder.emplace(mission->scenario, terrain, k);
      first_recorded = k;
      if (k > 0) say("joined late: statistics cover t >= " + std::to_string(mission->scenario.time_of(k)) + " s");
    }
    recorder->record(k, rows, used);
    for (const UavState& s : used) {
      worst_state_age = std::max(worst_state_age, mission->scenario.time_of(k) - s.time);
    }
    topics["clock"].expected += 1;
    topics["target_truth"].expected += 1;
    // In real time the world may use a UAV's state for two ticks (the next one was late): a
    // state is expected once. In lockstep the monitor does not read the state topic.
    for (const UavState& s : used) {
      if (state_reader == nullptr) break;
      const auto [last, fresh] = last_counted_state.try_emplace(s.uav, s.tick);
      if (!fresh && last->second == s.tick) continue;
      last->second = s.tick;
      topics["uav_state"].expected += 1;
      topics["uav_state/uav" + std::to_string(s.uav)].expected += 1;
    }
    last_recorded = k;
  }

  void forget_before(Tick k) {
    clocks.erase(clocks.begin(), clocks.lower_bound(k));
    truth.erase(truth.begin(), truth.lower_bound(k));
  }

  void advance() {
    if (!next_tick) {
      if (clocks.empty()) return;
      next_tick = clocks.begin()->first;
    }
    for (;;) {
      const Tick k = *next_tick;
      if (finished_at && k > *finished_at) return;
      if (auto used = complete(k)) {
        record(k, *used);
      } else {
        // Given up only when much later ticks are complete, or the world finished long ago.
        const auto clock = clocks.find(k);
        const bool waited = clock == clocks.end() || seconds_since(clock->second.seen) > kGiveUpSeconds;
        const bool later_complete = waited && complete(k + kGiveUpAfter).has_value();
        const bool grace_over = finished_at && seconds_since(finished_seen) > cfg.finish_grace;
        // A skipped tick is reported as missed by the recorder when the next one is recorded.
        if (!later_complete && !grace_over) return;
      }
      *next_tick = k + 1;
      forget_before(k);
    }
  }

  void progress() {
    if (cfg.quiet || !recorder || seconds_since(last_progress) < (tty ? 0.5 : 5.0)) return;
    const double wall = seconds_since(last_progress);
    const double sim = mission->scenario.time_of(last_recorded - progress_tick);
    last_progress = Clock::now();
    progress_tick = last_recorded;
    std::size_t alive = 0;
    if (const auto c = clocks.find(last_recorded); c != clocks.end()) alive = c->second.used.size();
    else if (auto lc = clocks.rbegin(); lc != clocks.rend()) alive = lc->second.used.size();
    char line[200];
    std::snprintf(line, sizeof line, "t = %7.1f s   x%.1f real time   tau so far %.1f s   UAVs alive %zu/%zu",
                  mission->scenario.time_of(last_recorded), wall > 0 ? sim / wall : 0.0,
                  recorder->tau_so_far(last_recorded), alive, mission->scenario.uavs.size());
    if (tty) {
      std::cerr << "\r\033[K" << line << std::flush;
    } else {
      std::cerr << "monitor: " << line << std::endl;
    }
  }

  int write_report() {
    if (!recorder) {
      say("no complete tick was received: nothing to report");
      return 1;
    }
    MissionReport report = recorder->finish(last_recorded, "distributed");
    for (auto& [name, account] : topics) report.topics[name] = account;
    const double period = report.observed_to - report.observed_from;
    // Each UAV publishes a snapshot every snapshot_interval ticks.
    const double snapshot_period = static_cast<double>(snapshot_interval(mission->scenario)) * mission->scenario.dt;
    report.topics["team_belief"].expected =
        static_cast<std::int64_t>(mission->scenario.uavs.size()) *
        static_cast<std::int64_t>(std::floor(period / snapshot_period));
    report.counters["barrier_timeouts"] = static_cast<double>(barrier_timeouts);
    report.counters["worst_state_age_s"] = worst_state_age;
    report.counters["wall_time_s"] = seconds_since(started);
    try {
      write_report_folder(cfg.out, report);
    } catch (const std::exception& e) {
      std::cerr << "monitor: " << e.what() << "\n";
      return 1;
    }
    if (tty && !cfg.quiet) std::cerr << "\r\033[K";
    say("report written to " + cfg.out.string() + " (tau = " + std::to_string(report.max_revisit) + " s)");
    return 0;
  }

  int run() {
    if (!receive_mission()) return 0;
    while (!stop.requested()) {
      drain_all();
      advance();
      progress();
      if (finished_at && (last_recorded >= *finished_at ||
                          seconds_since(finished_seen) > cfg.finish_grace)) {
        break;
      }
      // Batches of about 8 ticks (a clock and a truth sample each), well inside the world's
      // 32-tick window: with one wake-up per sample, the monitor took more CPU than a UAV and
      // halved the lockstep rate on 2 cores (measured 1400 against 2670 ticks/s without it).
      stop.doorbell().wait_for_rings(16, 0.02);
    }
    drain_all();
    advance();
    return write_report();
  }
};

MonitorNode::MonitorNode(MonitorConfig config, wire::StopSignal& stop)
    : impl_(std::make_unique<Impl>(std::move(config), stop)) {}

MonitorNode::~MonitorNode() = default;

int MonitorNode::run() { return impl_->run(); }

}  // namespace uavcov::monitor
