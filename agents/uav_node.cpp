#include "uav_node.hpp"

#include "bus_options.hpp"
#include "dds_time.hpp"
#include "exit_status.hpp"
#include "lost_writer_watch.hpp"
#include "mission_runner.hpp"
#include "qos.hpp"
#include "terrain_wire.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"
#include "wire_convert.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <string>

namespace uavcov::agents {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using wire::TimeMode;
using wire::seconds_since;
using wire::to_duration;

namespace {

std::uint64_t random_session() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) | device();
}

}  // namespace

struct UavNode::Impl {
  UavConfig cfg;
  wire::StopSignal& stop;

  // Lockstep: the clock reader's listener answers each tick itself, on the middleware's receive
  // thread, as the bare barrier does; handing every tick to the main thread through the doorbell
  // cost two more context switches per UAV and tick, which is what bounds the rate of a large
  // team on two cores. `lock` guards everything the listener touches; the main thread then only
  // keeps the writer alive, briefs a late joiner and retires the belief reader. Declared before
  // `bus`, so that they outlive the readers that call them.
  std::mutex lock;
  bool answering = false;  // lockstep and briefed: the listener steps the agent
  // A lockstep UAV whose first frame is not tick 0 joined late: before its first step it reads
  // the teammates' belief snapshots, for at most kLateBriefing.
  bool may_step = false;
  bool briefing_wanted = false;
  std::optional<std::chrono::steady_clock::time_point> briefing_since;
  static constexpr double kLateBriefing = 1.0;
  struct ClockListener final : dds::DataReaderListener {
    explicit ClockListener(Impl& n) : node(n) {}
    void on_data_available(dds::DataReader*) override { node.on_clock(); }
    Impl& node;
  };
  ClockListener clock_listener{*this};

  wire::Bus bus;
  std::uint64_t session = random_session();

  dds::DataReader* mission_reader = nullptr;
  dds::DataReader* terrain_reader = nullptr;
  dds::DataReader* state_reader = nullptr;
  dds::DataReader* clock_reader = nullptr;
  dds::DataReader* belief_reader = nullptr;
  dds::DataWriter* state_writer = nullptr;
  dds::DataWriter* belief_writer = nullptr;

  std::optional<Mission> mission;
  wire::MissionRuntime runtime;
  std::optional<UavAgent> agent;
  // Ticks with a frame for us, not yet answered, and the teammates' states the world used.
  struct PendingTick {
    CameraFrame frame;
    std::vector<UavState> teammates;
  };
  std::deque<PendingTick> pending;
  std::map<UavId, std::map<Tick, UavState>> team;  // real time: recent states of the teammates
  // Real time, per teammate: its instance and writer (to drop it when its liveliness is lost)
  // and when we last heard it.
  struct Link {
    dds::InstanceHandle_t instance;
    dds::InstanceHandle_t writer;
    Clock::time_point heard;
  };
  std::map<UavId, Link> links;
  std::vector<BeliefSnapshot> snapshots;                // received, not yet merged
  bool finished = false;
  // Real time: when the last clock of our mission came, and whether we hold for want of one.
  std::optional<Clock::time_point> last_clock;
  bool holding = false;
  std::int64_t malformed = 0;
  // The first few drops of each kind are told; one kind flooding must not hide another.
  std::map<std::string, int> malformed_told;
  void drop(const std::string& what, const std::string& why) {
    ++malformed;
    if (malformed_told[what]++ < 5) say("dropped a malformed " + what + ": " + why);
  }

  Impl(UavConfig c, wire::StopSignal& s) : cfg(std::move(c)), stop(s), bus(cfg.bus) {
    using namespace wire::topics;
    mission_reader = bus.reader(bus.topic<wire::MissionPubSubType>(kMission),
                                wire::mission_reader_qos(), &stop.doorbell());
    terrain_reader = bus.reader(bus.topic<wire::TerrainGridPubSubType>(kTerrain),
                                wire::terrain_reader_qos(), &stop.doorbell());
  }

  void say(const std::string& line) const {
    if (!cfg.quiet) std::cerr << "uav " << cfg.id << ": " << line << std::endl;
  }

  void wait(double seconds) { stop.doorbell().wait(seconds); }

  // The mission and, for uneven ground, its terrain, from the durable topics.
  bool receive_mission() {
    std::optional<wire::Mission> latest;
    for (;;) {
      wire::Mission sample;
      dds::SampleInfo info;
      while (mission_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) latest = sample;
      }
      if (latest) break;
      if (stop.requested()) return false;
      wait(0.5);
    }
    std::string why;
    auto m = wire::from_wire(*latest, &runtime, &why);
    if (!m) {
      std::cerr << "uav " << cfg.id << ": dropped a malformed mission: " << why << "\n";
      return receive_mission();
    }
    mission = std::move(*m);
    return true;
  }

  void create_team_entities() {
    using namespace wire::topics;
    const wire::QosSizing sizing{static_cast<std::int32_t>(mission->scenario.uavs.size()),
                                 static_cast<std::int32_t>(mission->scenario.targets.size())};
    auto* bell = &stop.doorbell();
    // Lockstep: the clock brings the teammates' states, and a teammates' reader here would make
    // every UAV discover every other (through a discovery server too, which passes on only the
    // participants a client shares a topic with): it is made only for the duplicate-id check.
    const bool lockstep = runtime.mode == TimeMode::lockstep;
    if (!lockstep || cfg.identity_check > 0.0) {
      state_reader = bus.reader(bus.topic<wire::UavStatePubSubType>(kUavState),
                                wire::state_reader_qos(runtime.mode, sizing), bell);
    }
    dds::DataReaderListener* clock_listener_or_bell = bell;
    if (runtime.mode == TimeMode::lockstep) clock_listener_or_bell = &clock_listener;
    clock_reader = bus.reader(bus.topic<wire::ClockPubSubType>(kClock),
                              wire::clock_reader_qos(runtime.mode), clock_listener_or_bell);
    // Lockstep: snapshots brief only a late joiner, and it makes its reader when it finds it is
    // one (fly_lockstep).
    if (!lockstep) belief_reader = make_belief_reader();
  }

  dds::DataReader* make_belief_reader() {
    const wire::QosSizing sizing{static_cast<std::int32_t>(mission->scenario.uavs.size()),
                                 static_cast<std::int32_t>(mission->scenario.targets.size())};
    return bus.reader(bus.topic<wire::BeliefSnapshotPubSubType>(wire::topics::kTeamBelief),
                               wire::belief_reader_qos(sizing), &stop.doorbell());
  }

  // Another live process already flying this id? Its durable state reaches us once discovery
  // has matched its writer; give discovery a bounded moment to settle first. Samples are taken
  // (a sample only read would be skipped by take_next_sample later) and teammates' kept.
  bool id_is_taken() {
    const auto start = Clock::now();
    std::int32_t matched = -1;
    auto stable_since = Clock::now();
    while (seconds_since(start) < cfg.identity_check + 2.0) {
      dds::SubscriptionMatchedStatus status;
      state_reader->get_subscription_matched_status(status);
      if (status.current_count != matched) {
        matched = status.current_count;
        stable_since = Clock::now();
      }
      if (drain_team()) return true;
      if (seconds_since(start) >= cfg.identity_check && seconds_since(stable_since) > 0.3) break;
      if (stop.requested()) break;
      wait(0.05);
    }
    return false;
  }

  void publish(const UavState& state) {
    wire::UavState w = wire::to_wire(state, runtime.mission_id, session);
    state_writer->write(&w);
    last_write = last_state = Clock::now();
  }

  // The state writer's liveliness is manual (idl/qos.cpp): each state written asserts it, and
  // while we have nothing to write (waiting for a clock, holding without a world) we assert it
  // here, so that only a dead, paused or cut-off process is taken for lost.
  // Until the first clock comes the state itself is sent again, once a lease: a world that took
  // us for lost while the team was still starting (a loaded machine can starve a process for
  // a lease) takes us back on the next state it receives.
  Clock::time_point last_write = Clock::now();  // a state or an assertion
  Clock::time_point last_state = Clock::now();
  void keep_alive() {
    if (!last_clock && seconds_since(last_state) >= wire::kUavLivelinessLease) {
      publish(agent->state());
      return;
    }
    if (seconds_since(last_write) < wire::kUavLivelinessLease / 4.0) return;
    state_writer->assert_liveliness();
    last_write = Clock::now();
  }

  // Lockstep, on the clock reader's listener thread: take the clocks and answer each tick.
  // Only this thread takes from the clock reader once we answer, so the reader's lock (held by
  // the middleware around this call) is never wanted by a thread that holds `lock`.
  void on_clock() {
    std::lock_guard<std::mutex> guard(lock);
    // Taken even before we answer: left in the reader, they would fill its history, which then
    // refuses the next samples (no further call here) and stalls the world's writer.
    drain_clock();
    if (!answering) {
      pending.clear();  // not briefed yet: the world puts no frame of ours in a clock before
      return;           // it has our first state
    }
    if (!may_step) {
      if (pending.empty()) return;
      if (pending.front().frame.tick != 0) {
        // A late joiner: the main thread fetches the snapshots first (brief_late_joiner).
        if (!briefing_wanted) stop.doorbell().ring();
        briefing_wanted = true;
        return;
      }
      may_step = true;  // flying from the start: there is nothing to be briefed on
    }
    drain_beliefs();
    step_pending();
    if (finished || left_out_since) stop.doorbell().ring();
  }

  // Takes the teammates' states; returns whether another live process publishes our id.
  bool drain_team() {
    wire::UavState sample;
    dds::SampleInfo info;
    const wire::Expectations expect{&*mission};
    bool taken = false;
    while (state_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        // The teammate's writer lost its liveliness (killed, or cut off by a partition): it
        // leaves our Voronoi partition until its states come again.
        if (info.instance_state != dds::ALIVE_INSTANCE_STATE) {
          for (const auto& [id, link] : links) {
            if (link.instance == info.instance_handle) {
              forget_teammate(id, "liveliness");
              break;
            }
          }
        }
        continue;
      }
      if (sample.uav_id() == cfg.id) {
        if (sample.session() != session && info.instance_state == dds::ALIVE_INSTANCE_STATE) {
          taken = true;
          if (state_writer != nullptr) {
            say("another process publishes as UAV " + std::to_string(cfg.id) + " (session " +
                std::to_string(sample.session()) + "): two UAVs share an id");
          }
        }
        continue;
      }
      if (sample.mission_id() != runtime.mission_id) continue;
      std::string why;
      auto s = wire::from_wire(sample, expect, &why);
      if (!s) {
        drop("teammate state", why);
        continue;
      }
      const UavId id = s->uav;
      if (state_writer != nullptr && team.find(id) == team.end()) {
        say("teammate " + std::to_string(id) + " joined: partition over " + std::to_string(team.size() + 2) + " UAVs");
      }
      links[id] = {info.instance_handle, info.publication_handle, Clock::now()};
      auto& history = team[id];
      history[s->tick] = std::move(*s);
      while (history.size() > 64) history.erase(history.begin());
    }
    return taken;
  }

  void forget_teammate(UavId id, const std::string& why) {
    links.erase(id);
    if (team.erase(id) > 0) {
      say("teammate " + std::to_string(id) + " lost (" + why + "): partition over " +
          std::to_string(team.size() + 1) + " UAVs");
    }
  }

  // A teammate whose state writer lost its liveliness leaves the partition; so does one silent
  // for 1.5 leases (the watch names only the last of two writers lost between polls).
  wire::LostWriterWatch team_liveliness;
  void check_team_liveliness() {
    if (const auto lost = team_liveliness.poll(*state_reader)) {
      for (const auto& [id, link] : links) {
        if (link.writer == *lost) {
          forget_teammate(id, "liveliness");
          break;
        }
      }
    }
    for (auto it = links.begin(); it != links.end();) {
      const UavId id = it->first;
      const double silent = seconds_since(it->second.heard);
      ++it;
      if (silent > 1.5 * wire::kUavLivelinessLease) forget_teammate(id, "silent for 1.5 s");
    }
  }

  // Each clock sample carries our camera frame and, in lockstep, exactly the teammates' states
  // the world used for that tick: what the in-process runner hands each agent.
  void drain_clock() {
    wire::Clock sample;
    dds::SampleInfo info;
    const wire::Expectations expect{&*mission};
    while (clock_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || sample.mission_id() != runtime.mission_id) continue;
      std::string why;
      auto tick = wire::from_wire(sample, expect, &why);
      if (!tick) {
        drop("clock sample", why);
        continue;
      }
      if (tick->finished) {
        // The last clock carries no frames: that is the end, not being left out of the team.
        finished = true;
        continue;
      }
      last_clock = Clock::now();
      if (holding) {
        holding = false;
        say("the world is back (tick " + std::to_string(tick->tick) + "): resuming");
      }
      const auto own = std::find_if(tick->frames.begin(), tick->frames.end(),
                                    [&](const CameraFrame& f) { return f.uav == cfg.id; });
      if (own == tick->frames.end()) {  // not (yet, or no longer) in the world's team
        if (!left_out_since) {
          left_out_since = Clock::now();
          if (agent) say("tick " + std::to_string(tick->tick) + " came without our frame: not in the world's team");
        }
        continue;
      }
      left_out_since.reset();
      if (!pending.empty() && own->tick <= pending.back().frame.tick) continue;
      PendingTick p{std::move(*own), {}};
      for (UavState& s : tick->states) {
        if (s.uav != cfg.id) p.teammates.push_back(std::move(s));
      }
      pending.push_back(std::move(p));
    }
  }

  void drain_beliefs() {
    wire::BeliefSnapshot sample;
    dds::SampleInfo info;
    const wire::Expectations expect{&*mission};
    while (belief_reader && belief_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || sample.uav_id() == cfg.id) continue;
      if (sample.mission_id() != runtime.mission_id) continue;
      std::string why;
      auto b = wire::from_wire(sample, expect, &why);
      if (!b) {
        drop("belief snapshot", why);
        continue;
      }
      snapshots.push_back(std::move(*b));
    }
  }

  // Real time: the latest state of each teammate, as the team's radio delivered it.
  std::vector<UavState> latest_team() const {
    std::vector<UavState> out;
    for (const auto& [id, history] : team) {
      if (!history.empty()) out.push_back(history.rbegin()->second);
    }
    return out;
  }

  void step(const CameraFrame& frame, const std::vector<UavState>& teammates) {
    const Scenario& s = mission->scenario;
    // Lockstep merges only what the state channel has delivered already, which keeps runs
    // identical to the in-process runner; real time merges everything.
    const double up_to = runtime.mode == TimeMode::lockstep ? s.time_of(frame.tick - 1) : frame.time;
    for (const BeliefSnapshot& b : snapshots) agent->merge_snapshot(b, up_to);
    snapshots.clear();
    const UavState next = agent->step(frame, teammates);
    publish(next);
    if (next.tick % snapshot_interval(s) == 0) {
      wire::BeliefSnapshot w = wire::to_wire(agent->snapshot(), runtime.mission_id);
      belief_writer->write(&w);
    }
  }

  // Real time: no clock for world_timeout means the world is gone. Nothing moves without it (it
  // owns the clock and our camera), so we hold our last pose and command and say so once. A
  // restarted world is a new mission; while holding we watch for one and re-brief on it.
  // Returns false when we cannot join the new mission.
  bool watch_world() {
    if (runtime.mode != TimeMode::realtime || !last_clock) return true;
    if (!holding && seconds_since(*last_clock) > cfg.world_timeout) {
      holding = true;
      char line[160];
      std::snprintf(line, sizeof line, "no clock from the world for %.1f s: holding at tick %lld until it returns",
                    seconds_since(*last_clock), static_cast<long long>(agent->state().tick));
      say(line);
    }
    if (!holding) return true;
    wire::Mission sample;
    dds::SampleInfo info;
    std::optional<wire::Mission> latest;
    while (mission_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && sample.mission_id() != runtime.mission_id) latest = sample;
    }
    if (!latest) return true;
    return rebrief(*latest);
  }

  // A new mission from a restarted world: it starts again at tick 0, so the UAV starts again as
  // a freshly launched one (own pose from the roster, empty belief, briefed by the durable
  // snapshots); nothing of the old mission's time base carries over.
  bool rebrief(const wire::Mission& w) {
    wire::MissionRuntime next;
    std::string why;
    auto m = wire::from_wire(w, &next, &why);
    if (!m) {
      say("dropped a malformed mission: " + why);
      return true;
    }
    const auto& roster = m->scenario.uavs;
    if (next.mode != runtime.mode ||
        std::none_of(roster.begin(), roster.end(), [&](const UavSpec& u) { return u.id == cfg.id; })) {
      say("new mission " + next.mission_id + " has another mode or leaves us out of its roster: stopping");
      return false;
    }
    say("new mission " + next.mission_id + " (the world restarted): re-briefing from tick 0");
    mission = std::move(*m);
    runtime = next;
    pending.clear();
    team.clear();
    links.clear();
    snapshots.clear();
    last_clock.reset();
    holding = false;
    agent.emplace(*mission, cfg.id, cfg.agent);
    publish(agent->initial_state());
    return true;
  }

  // A world that dropped us (our link was cut long enough for our liveliness to
  // lapse) sends clocks without our frame, and we step only on a frame: without this the two
  // would wait for each other for ever. Our latest state, sent again, lets the world take us
  // back into the team.
  std::optional<Clock::time_point> left_out_since;
  Clock::time_point last_announce = Clock::now();
  void announce_if_left_out() {
    if (!left_out_since || seconds_since(*left_out_since) < 1.0 || seconds_since(last_announce) < 1.0) return;
    last_announce = Clock::now();
    say("the world's clock goes on without us: announcing our state again");
    publish(agent->state());
  }

  int fly() {
    if (runtime.mode == TimeMode::lockstep) return fly_lockstep();
    while (!stop.requested() && !finished) {
      if (!watch_world()) return 1;
      drain_clock();
      drain_team();
      check_team_liveliness();
      drain_beliefs();
      if (finished) break;
      if (!pending.empty()) {
        // Real time: late frames are stale; act on the newest with the teammates' latest news.
        step(pending.back().frame, latest_team());
        pending.clear();
      }
      announce_if_left_out();
      keep_alive();
      wait(0.2);
    }
    return 0;
  }

  // Lockstep: the listener answers the ticks (on_clock); this thread watches the rest.
  int fly_lockstep() {
    for (;;) {
      dds::DataReader* retired = nullptr;
      bool brief = false;
      {
        std::lock_guard<std::mutex> guard(lock);
        if (stop.requested() || finished) {
          answering = false;
          break;
        }
        brief = briefing_wanted && !briefing_since;
        if (briefing_since && !may_step) brief_late_joiner();
        if (belief_reader != nullptr && agent->state().tick > 0) {
          // The teammates' states in every clock carry all the team learns (merging snapshots
          // on top was measured to change nothing), so after the snapshots that brief a late
          // joiner, the N^2 belief deliveries would be pure cost.
          retired = belief_reader;
          belief_reader = nullptr;
        }
        announce_if_left_out();
        keep_alive();
      }
      // Outside `lock`: creating or deleting a reader waits for the receive thread, which may
      // be waiting for `lock` in on_clock.
      if (retired != nullptr) bus.subscriber()->delete_datareader(retired);
      if (brief) {
        say("joined a mission in flight: reading the teammates' belief snapshots first");
        dds::DataReader* reader = make_belief_reader();
        std::lock_guard<std::mutex> guard(lock);
        belief_reader = reader;
        briefing_since = Clock::now();
      }
      wait(briefing_wanted && !may_step ? 0.05 : 0.2);
    }
    return 0;
  }

  // Steps the frames that waited once every teammate's snapshot came, or kLateBriefing passed.
  void brief_late_joiner() {
    drain_beliefs();
    std::set<UavId> briefed_by;
    for (const BeliefSnapshot& b : snapshots) briefed_by.insert(b.uav);
    const std::size_t teammates = mission->scenario.uavs.size() - 1;
    if (briefed_by.size() < teammates && seconds_since(*briefing_since) < kLateBriefing) return;
    say("briefed by " + std::to_string(briefed_by.size()) + " of " + std::to_string(teammates) +
        " teammates' snapshots");
    may_step = true;
    step_pending();
  }

  // Lockstep: answers every tick received, in order.
  void step_pending() {
    for (; !pending.empty() && !stop.requested(); pending.pop_front()) {
      step(pending.front().frame, pending.front().teammates);
    }
  }

  int run() {
    say("waiting for the mission");
    if (!receive_mission()) return 0;
    const auto& roster = mission->scenario.uavs;
    if (std::none_of(roster.begin(), roster.end(), [&](const UavSpec& u) { return u.id == cfg.id; })) {
      std::string ids;
      for (const UavSpec& u : roster) ids += (ids.empty() ? "" : ", ") + std::to_string(u.id);
      std::cerr << "uav " << cfg.id << ": id " << cfg.id << " is not in the roster of mission "
                << runtime.mission_id << " (" << ids << ")\n";
      return 2;
    }
    create_team_entities();
    if (cfg.identity_check > 0.0 && id_is_taken()) {
      std::cerr << "uavcov-uav: UAV id " << cfg.id
                << " is already flying on this domain (another uavcov-uav --id " << cfg.id
                << " is running); refusing to start a second one\n";
      return 2;
    }
    if (runtime.mode == TimeMode::lockstep) {
      // Teammates' states come inside the clock; reading them here too would make N^2
      // deliveries per tick for nothing.
      if (state_reader != nullptr) bus.subscriber()->delete_datareader(state_reader);
      state_reader = nullptr;
    }
    state_writer = bus.writer(bus.topic<wire::UavStatePubSubType>(wire::topics::kUavState),
                              wire::state_writer_qos(runtime.mode));
    belief_writer = bus.writer(bus.topic<wire::BeliefSnapshotPubSubType>(wire::topics::kTeamBelief),
                               wire::belief_writer_qos());
    {
      std::lock_guard<std::mutex> guard(lock);
      agent.emplace(*mission, cfg.id, cfg.agent);
      // Before our first state: the world puts our frame in no clock before it has that.
      answering = runtime.mode == TimeMode::lockstep;
      publish(agent->initial_state());
    }
    say("briefed on " + mission->scenario.name + " (mission " + runtime.mission_id + "), ready");
    const int code = fly();
    if (finished) say(kUavMissionEnded);
    state_writer->wait_for_acknowledgments(to_duration(2.0));
    return code;
  }
};

UavNode::UavNode(UavConfig config, wire::StopSignal& stop)
    : impl_(std::make_unique<Impl>(std::move(config), stop)) {}

UavNode::~UavNode() = default;

int UavNode::run() { return impl_->run(); }

}  // namespace uavcov::agents
