#include "world_node.hpp"

#include "dds_time.hpp"
#include "lost_writer_watch.hpp"
#include "briefing.hpp"
#include "qos.hpp"
#include "terrain_factory.hpp"
#include "terrain_wire.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"
#include "world_sim.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <optional>
#include <sstream>
#include <thread>

namespace uavcov::world {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using wire::TimeMode;
using wire::seconds_since;
using wire::to_duration;

namespace {

std::string make_mission_id(const std::string& name) {
  std::random_device device;
  std::ostringstream id;
  id << name << '-' << std::hex << (static_cast<std::uint64_t>(device()) << 32 | device());
  return id.str();
}

}  // namespace

struct WorldNode::Impl {
  struct UavSlot {
    bool live = false;
    std::map<Tick, UavState> states;  // the recent ones, by the tick of their pose
    std::int64_t barrier_timeouts = 0;
    std::optional<Tick> last_relayed;  // tick of the state the last clock carried
    // The last tick whose clock carried this UAV's frame: the barrier of the next tick waits for
    // its answer, and only then (a UAV that joins during a barrier was sent no frame to answer).
    std::optional<Tick> framed;
    dds::InstanceHandle_t handle;
    dds::InstanceHandle_t writer;  // the UAV process's state writer, for its liveliness
  };

  WorldConfig cfg;
  wire::StopSignal& stop;
  std::shared_ptr<const Terrain> terrain;
  Mission mission;
  WorldSim sim;
  std::string mission_id;
  wire::Bus bus;
  dds::DataWriter* mission_writer = nullptr;
  dds::DataWriter* terrain_writer = nullptr;
  dds::DataWriter* clock_writer = nullptr;
  dds::DataWriter* truth_writer = nullptr;
  dds::DataReader* state_reader = nullptr;
  std::map<UavId, UavSlot> uavs;
  std::int64_t malformed = 0;
  std::int64_t other_mission = 0;
  std::int64_t barrier_timeouts = 0;

  Impl(WorldConfig c, wire::StopSignal& s)
      : cfg(std::move(c)),
        stop(s),
        terrain(make_terrain(cfg.scenario)),
        mission(make_mission(cfg.scenario)),
        sim(cfg.scenario, terrain),
        mission_id(make_mission_id(cfg.scenario.name)),
        bus(cfg.bus) {
    const wire::QosSizing sizing{static_cast<std::int32_t>(cfg.scenario.uavs.size()),
                                 static_cast<std::int32_t>(cfg.scenario.targets.size())};
    using namespace wire::topics;
    mission_writer = bus.writer(bus.topic<wire::MissionPubSubType>(kMission), wire::mission_writer_qos());
    terrain_writer =
        bus.writer(bus.topic<wire::TerrainGridPubSubType>(kTerrain), wire::terrain_writer_qos());
    clock_writer = bus.writer(bus.topic<wire::ClockPubSubType>(kClock), wire::clock_writer_qos(cfg.mode));
    truth_writer = bus.writer(bus.topic<wire::TruthFramePubSubType>(kTargetTruth),
                              wire::truth_writer_qos(cfg.mode));
    state_reader = bus.reader(bus.topic<wire::UavStatePubSubType>(kUavState),
                              wire::state_reader_qos(cfg.mode, sizing), &stop.doorbell());
    for (const UavSpec& u : cfg.scenario.uavs) uavs[u.id];
  }

  void say(const std::string& line) const {
    if (!cfg.quiet) std::cerr << "world: " << line << std::endl;
  }

  std::vector<UavId> live_ids() const {
    std::vector<UavId> ids;
    for (const auto& [id, slot] : uavs) {
      if (slot.live) ids.push_back(id);
    }
    return ids;
  }

  // Takes every pending state sample; keeps the valid ones of this mission, counts the rest.
  void drain_states() {
    wire::UavState sample;
    dds::SampleInfo info;
    while (state_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        if (info.instance_state != dds::ALIVE_INSTANCE_STATE) mark_lost(info.instance_handle);
        continue;
      }
      if (sample.mission_id() != mission_id) {
        ++other_mission;  // a UAV still on a previous mission, or not yet briefed
        continue;
      }
      std::string why;
      auto state = wire::from_wire(sample, {&mission}, &why);
      if (!state) {
        if (malformed++ < 5) say("dropped a malformed UAV state: " + why);
        continue;
      }
      UavSlot& slot = uavs[state->uav];
      slot.handle = info.instance_handle;
      slot.writer = info.publication_handle;
      if (!slot.live) {
        slot.live = true;
        say("UAV " + std::to_string(state->uav) + " joined");
      }
      slot.states[state->tick] = std::move(*state);
      while (slot.states.size() > 16) slot.states.erase(slot.states.begin());
    }
    check_liveliness();
  }

  // The UAV whose state writer lost its liveliness leaves the team.
  wire::LostWriterWatch liveliness;
  void check_liveliness() {
    const auto lost = liveliness.poll(*state_reader);
    if (!lost) return;
    for (auto& [id, slot] : uavs) {
      if (slot.live && slot.writer == *lost) mark_lost(slot.handle);
    }
  }

  void mark_lost(const dds::InstanceHandle_t& handle) {
    for (auto& [id, slot] : uavs) {
      if (slot.live && slot.handle == handle) {
        slot.live = false;
        // A restarted process starts again from its tick-0 state: its old states must not be
        // taken for newer ones.
        slot.states.clear();
        slot.last_relayed.reset();
        say("UAV " + std::to_string(id) + " lost (liveliness): it leaves the team");
      }
    }
  }

  // Waits for data or the stop signal, at most `seconds`; drains what came.
  void wait_for_data(double seconds) {
    stop.doorbell().wait(seconds);
    drain_states();
  }

  bool owes_answer(const UavSlot& slot, Tick tick) const {
    return slot.live && slot.framed == tick - 1 && slot.states.find(tick) == slot.states.end();
  }

  bool everyone_answered(Tick tick) const {
    for (const auto& [id, slot] : uavs) {
      if (owes_answer(slot, tick)) return false;
    }
    return true;
  }

  void publish_briefing() {
    wire::MissionRuntime runtime{mission_id, cfg.mode, cfg.rate};
    wire::Mission m = wire::to_wire(mission, runtime);
    mission_writer->write(&m);
    wire::TerrainGrid grid = wire::terrain_to_wire(*terrain, cfg.scenario, mission_id);
    terrain_writer->write(&grid);
  }

  // Before tick 0: the roster's UAVs, their clock readers and (lockstep) a monitor.
  bool wait_for_team() {
    const auto start = Clock::now();
    std::string roster;
    for (const auto& [id, slot] : uavs) roster += (roster.empty() ? "" : ", ") + std::to_string(id);
    say("mission " + mission_id + ": waiting for UAVs " + roster + " (up to " +
        std::to_string(static_cast<int>(cfg.start_timeout)) + " s)");
    for (;;) {
      drain_states();
      const std::size_t live = live_ids().size();
      dds::PublicationMatchedStatus clock;
      clock_writer->get_publication_matched_status(clock);
      if (live == uavs.size() && static_cast<std::size_t>(clock.current_count) >= live) break;
      if (stop.requested()) return false;
      if (seconds_since(start) > cfg.start_timeout) {
        if (live == 0) {
          std::cerr << "world: no UAV joined within " << cfg.start_timeout
                    << " s (start uavcov-uav --id N for the roster's ids)\n";
          return false;
        }
        say("start timeout: flying with " + std::to_string(live) + " of " +
            std::to_string(uavs.size()) + " UAVs");
        break;
      }
      wait_for_data(0.05);
    }
    if (cfg.mode == TimeMode::lockstep && cfg.monitor_wait > 0.0) {
      const auto monitor_start = Clock::now();
      dds::PublicationMatchedStatus truth;
      truth_writer->get_publication_matched_status(truth);
      if (truth.current_count == 0) {
        say("waiting for a monitor (up to " + std::to_string(static_cast<int>(cfg.monitor_wait)) +
            " s; --monitor-wait 0 starts without one)");
      }
      while (truth.current_count == 0 && seconds_since(monitor_start) < cfg.monitor_wait) {
        if (stop.requested()) return false;
        wait_for_data(0.05);
        truth_writer->get_publication_matched_status(truth);
      }
    }
    return true;
  }

  // The latest state of each live UAV with a pose at or before `tick`, as the clock relays it.
  // When a barrier timeout made the world skip one of a UAV's states, the observations of the
  // skipped ones ride along with the newer state, so the team loses no sighting.
  std::vector<UavState> states_for(Tick tick) {
    std::vector<UavState> out;
    for (auto& [id, slot] : uavs) {
      if (!slot.live || slot.states.empty()) continue;
      auto it = slot.states.upper_bound(tick);
      if (it == slot.states.begin()) continue;
      const UavState& latest = std::prev(it)->second;
      UavState relayed = latest;
      if (slot.last_relayed && *slot.last_relayed < latest.tick) {
        relayed.observed.clear();
        for (auto s = slot.states.upper_bound(*slot.last_relayed); s != it; ++s) {
          relayed.observed.insert(relayed.observed.end(), s->second.observed.begin(),
                                  s->second.observed.end());
        }
      } else if (slot.last_relayed && *slot.last_relayed == latest.tick) {
        relayed.observed.clear();  // relayed already: its sightings are not news
      }
      slot.last_relayed = latest.tick;
      out.push_back(std::move(relayed));
    }
    return out;
  }

  void publish_tick(Tick k, bool finished) {
    const std::vector<TargetTruth> truth = sim.truth(k);
    wire::TruthFrame truth_frame = wire::to_wire(k, cfg.scenario.time_of(k), truth, mission_id);
    truth_writer->write(&truth_frame);
    wire::ClockTick tick;
    tick.tick = k;
    tick.time = cfg.scenario.time_of(k);
    tick.finished = finished;
    tick.barrier_timeouts = static_cast<std::uint64_t>(barrier_timeouts);
    std::vector<UavPosition> positions;
    tick.states = states_for(k);
    for (const UavState& s : tick.states) positions.push_back({s.uav, s.position});
    if (!finished) {
      const TickCoverage coverage = compute_coverage(cfg.scenario.camera, *terrain, truth, positions);
      tick.frames = sim.camera_frames(k, truth, positions, coverage);
      for (const CameraFrame& f : tick.frames) uavs[f.uav].framed = k;
    }
    wire::Clock clock = wire::to_wire(tick, mission_id);
    clock_writer->write(&clock);
  }

  void lockstep_barrier(Tick answered_tick) {
    const auto start = Clock::now();
    while (!everyone_answered(answered_tick) && !stop.requested()) {
      const double left = cfg.barrier_timeout - seconds_since(start);
      if (left <= 0.0) {
        for (auto& [id, slot] : uavs) {
          if (owes_answer(slot, answered_tick)) {
            ++slot.barrier_timeouts;
            ++barrier_timeouts;
          }
        }
        return;
      }
      wait_for_data(left);
    }
  }

  int run() {
    publish_briefing();
    if (!wait_for_team()) return stop.requested() ? 0 : 1;
    const Tick last = cfg.scenario.tick_count();
    const auto start = Clock::now();
    say("flying " + std::to_string(last) + " ticks (" +
        (cfg.mode == TimeMode::lockstep ? std::string("lockstep") : "real time x" + std::to_string(cfg.rate)) + ")");
    Tick k = 0;
    for (; k <= last && !stop.requested(); ++k) {
      drain_states();
      publish_tick(k, k == last);
      if (k == last) break;
      if (cfg.mode == TimeMode::lockstep) {
        lockstep_barrier(k + 1);
      } else {
        const double due = cfg.scenario.time_of(k + 1) / cfg.rate;
        for (double left = due - seconds_since(start); left > 0.0 && !stop.requested();
             left = due - seconds_since(start)) {
          wait_for_data(left);
        }
      }
    }
    if (stop.requested() && k < last) {
      // Tell everyone the mission ends here, so the monitor writes its report now.
      publish_tick(std::min(k, last), true);
    }
    const double wall = seconds_since(start);
    // Let the last samples reach the readers before the participant goes away.
    clock_writer->wait_for_acknowledgments(to_duration(3.0));
    truth_writer->wait_for_acknowledgments(to_duration(3.0));
    char line[200];
    std::snprintf(line, sizeof line, "%lld ticks in %.2f s (%.0f ticks/s), %lld barrier timeouts, %lld malformed states dropped",
                  static_cast<long long>(k), wall, wall > 0 ? static_cast<double>(k) / wall : 0.0,
                  static_cast<long long>(barrier_timeouts), static_cast<long long>(malformed));
    say(line);
    return 0;
  }
};

WorldNode::WorldNode(WorldConfig config, wire::StopSignal& stop)
    : impl_(std::make_unique<Impl>(std::move(config), stop)) {}

WorldNode::~WorldNode() = default;

int WorldNode::run() { return impl_->run(); }

}  // namespace uavcov::world
