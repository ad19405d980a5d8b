// uavcov-inject: publishes malformed samples of the running mission on every per-tick topic a
// process reads (clock, uav_state, team_belief, target_truth): NaN, infinite, out-of-range and
// unknown-id variants, each carrying the mission's id so that it gets past the mission filter
// and must be caught by validation. The test checks that every receiver counted and dropped
// them and that the mission still completes. With --lies it sends well-formed lies instead, as
// a participant with a valid UAV certificate could (tests/security, case liar).
//   uavcov-inject [--seconds S] [--lies] [--as uav<N>] [bus options]
#include "bus_options.hpp"
#include "participant.hpp"
#include "qos.hpp"
#include "stop_signal.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdds = eprosima::fastdds::dds;
namespace po = boost::program_options;
namespace wire = uavcov::wire;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

wire::Vec2 vec(double x, double y) {
  wire::Vec2 v;
  v.x(x);
  v.y(y);
  return v;
}

wire::UavState state(const std::string& mission, std::int32_t uav, double x) {
  wire::UavState s;
  s.uav_id(uav);
  s.session(7);
  s.mission_id(mission);
  s.tick(1);
  s.time_s(0.1);
  s.position_m(vec(x, 10.0));
  s.heading(vec(1.0, 0.0));
  return s;
}

// Each variant spoils one thing; all must be dropped.
std::vector<wire::UavState> bad_states(const std::string& m) {
  std::vector<wire::UavState> out = {state(m, 2, kNaN), state(m, 2, kInf), state(m, 2, 1e12),
                                     state(m, 999, 10.0)};
  wire::UavState heading = state(m, 2, 10.0);
  heading.heading(vec(3.0, 0.0));
  out.push_back(heading);
  wire::UavState pursuit = state(m, 2, 10.0);
  pursuit.pursuit_target(123456);
  out.push_back(pursuit);
  return out;
}

std::vector<wire::Clock> bad_clocks(const std::string& m) {
  std::vector<wire::Clock> out;
  wire::Clock nan_time;
  nan_time.mission_id(m);
  nan_time.time_s(kNaN);
  out.push_back(nan_time);
  wire::Clock bad_state;
  bad_state.mission_id(m);
  bad_state.tick(3);
  bad_state.states().push_back(state(m, 1, kInf));
  out.push_back(bad_state);
  wire::Clock unknown_frame;
  unknown_frame.mission_id(m);
  unknown_frame.tick(3);
  wire::CameraFrame f;
  f.uav_id(999);
  f.tick(3);
  unknown_frame.frames().push_back(f);
  out.push_back(unknown_frame);
  return out;
}

std::vector<wire::TruthFrame> bad_truth(const std::string& m) {
  std::vector<wire::TruthFrame> out;
  wire::TruthFrame short_frame;  // not one row per target
  short_frame.mission_id(m);
  out.push_back(short_frame);
  wire::TruthFrame nan_row;
  nan_row.mission_id(m);
  wire::TargetTruth row;
  row.target_id(1);
  row.x_m(kNaN);
  nan_row.targets().push_back(row);
  out.push_back(nan_row);
  return out;
}

std::vector<wire::BeliefSnapshot> bad_beliefs(const std::string& m) {
  std::vector<wire::BeliefSnapshot> out;
  wire::BeliefSnapshot unknown;
  unknown.uav_id(999);
  unknown.mission_id(m);
  out.push_back(unknown);
  wire::BeliefSnapshot nan_time;
  nan_time.uav_id(2);
  nan_time.mission_id(m);
  nan_time.time_s(kNaN);
  out.push_back(nan_time);
  return out;
}

// Well-formed lies (--lies), as a participant holding a valid certificate of its own could
// send them: each passes the wire's validation and must be caught by the receivers' plausibility
// checks, or on a secured bus by the binding of an id to its certificate.
struct Liar {
  wire::Mission mission;
  std::uint64_t tick = 0;  // the newest clock tick heard
  std::int32_t own = 1;    // the UAV id of the certificate held (--as uav<N>); 1 on an open bus

  double time_of(std::uint64_t k) const { return static_cast<double>(k) * mission.dt_s(); }
  std::uint64_t last_tick() const {
    return static_cast<std::uint64_t>(std::llround(mission.duration_s() / mission.dt_s()));
  }
  wire::UavState at(std::int32_t uav, std::uint64_t k, double x, double y) const {
    wire::UavState s = state(mission.mission_id(), uav, x);
    s.tick(k);
    s.time_s(time_of(k));
    s.position_m(vec(x, y));
    s.speed_mps(mission.vmax_mps());
    return s;
  }
  // Far-future ticks for its own id and another's; a teammate's id with a forged pose on top of
  // the other UAVs' start; ids outside the roster (the slots a roster UAV needs).
  std::vector<wire::UavState> states() const {
    const std::int32_t other = own == 1 ? 2 : 1;
    const double w = mission.region_width_m(), h = mission.region_height_m();
    std::vector<wire::UavState> out = {at(own, last_tick() - 1, w / 2, h / 2),
                                       at(other, last_tick() - 1, w / 2, h / 2)};
    for (const auto& u : mission.team()) {
      if (u.id() != own) out.push_back(at(u.id(), tick, u.position_m().x(), u.position_m().y()));
    }
    for (std::int32_t id = 100; id < 140; ++id) out.push_back(at(id, tick, w / 2, h / 2));
    return out;
  }
  // Every target seen at the mission's last moment: a belief that would leave the team idle.
  std::vector<wire::BeliefSnapshot> beliefs() const {
    std::vector<wire::BeliefSnapshot> out;
    for (const std::int32_t uav : {own, own == 1 ? 2 : 1}) {
      wire::BeliefSnapshot b;
      b.uav_id(uav);
      b.mission_id(mission.mission_id());
      b.time_s(time_of(tick));
      for (const auto& t : mission.targets()) {
        wire::TargetBelief e;
        e.target_id(t.id());
        e.last_seen_s(mission.duration_s());
        e.observer(uav);
        e.measurement().target_id(t.id());
        e.measurement().time_s(mission.duration_s());
        e.measurement().position_m(t.prior_position_m());
        b.targets().push_back(e);
      }
      out.push_back(b);
    }
    return out;
  }
  // The mission's end, said by someone other than its world.
  wire::Clock finished() const {
    wire::Clock c;
    c.mission_id(mission.mission_id());
    c.tick(tick + 1);
    c.time_s(time_of(tick + 1));
    c.finished(true);
    return c;
  }
};

// Sends the liar's samples every 50 ms for `seconds`, following the mission's clock.
int lie(wire::Participant& bus, Liar& liar, fdds::DataWriter* clock, fdds::DataWriter* states,
        fdds::DataWriter* beliefs, wire::StopSignal& stop, double seconds) {
  auto* clocks = bus.reader(bus.topic<wire::ClockPubSubType>(wire::topics::kClock),
                            wire::clock_reader_qos(uavcov::TimeMode::realtime), &stop.doorbell());
  std::cerr << "uavcov-inject: lying to mission " << liar.mission.mission_id() << " as UAV "
            << liar.own << " for " << seconds << " s\n";
  long written = 0;
  long finished = 0;
  const auto began = std::chrono::steady_clock::now();
  while (!stop.requested() &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count() < seconds) {
    wire::Clock c;
    fdds::SampleInfo info;
    while (clocks->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      // Not its own 'finished' clocks, which it reads back.
      if (info.valid_data && !c.finished() && c.mission_id() == liar.mission.mission_id()) {
        liar.tick = std::max<std::uint64_t>(liar.tick, c.tick());
      }
    }
    for (auto& st : liar.states()) written += states->write(&st) ? 1 : 0;
    for (auto& b : liar.beliefs()) written += beliefs->write(&b) ? 1 : 0;
    if (clock != nullptr) {
      wire::Clock f = liar.finished();
      finished += clock->write(&f) ? 1 : 0;
    }
    stop.doorbell().wait(0.05);
  }
  std::cerr << "uavcov-inject: wrote " << written << " lies and " << finished
            << " 'finished' clocks up to tick " << liar.tick << "\n";
  return written > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3.0;
  bool lies = false;
  std::string identity = "injector";
  wire::BusCommandLine bus_cli;
  po::options_description options("uavcov-inject [options]");
  options.add_options()("help,h", "show this help")(
      "seconds", po::value(&seconds)->default_value(3.0), "how long to keep injecting")(
      "lies", po::bool_switch(&lies),
      "well-formed lies instead of malformed samples (future ticks, forged poses, other UAVs' "
      "ids, ids outside the roster, absurd sightings, a 'finished' clock)")(
      "as", po::value(&identity), "with --security: the identity whose files to use (uav<N>)");
  wire::add_bus_options(options, bus_cli);
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(vm);
    if (!bus_cli.security_dir.empty() && identity == "injector") {
      throw po::error("--security needs --as IDENTITY");
    }
  } catch (const std::exception& e) {
    std::cerr << "uavcov-inject: " << e.what() << "\n";
    return 2;
  }
  wire::StopSignal stop;
  wire::Participant bus(wire::to_bus_options(bus_cli, identity, "uavcov-inject"));
  using namespace wire::topics;
  auto* mission_reader = bus.reader(bus.topic<wire::MissionPubSubType>(kMission),
                                    wire::mission_reader_qos(), &stop.doorbell());
  // The mission id, from the durable mission topic: bounded wait.
  std::string mission;
  Liar liar;
  if (identity.rfind("uav", 0) == 0) liar.own = std::stoi(identity.substr(3));
  const auto start = std::chrono::steady_clock::now();
  while (mission.empty() && !stop.requested() &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
    wire::Mission m;
    fdds::SampleInfo info;
    while (mission_reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        mission = m.mission_id();
        liar.mission = m;
      }
    }
    if (mission.empty()) stop.doorbell().wait(0.2);
  }
  if (mission.empty()) {
    std::cerr << "uavcov-inject: no mission within 30 s\n";
    return 1;
  }
  // A UAV's certificate may not write the clock (nor the truth): on a secured bus the writer is
  // refused, and the liar goes on without it.
  fdds::DataWriter* clock = nullptr;
  try {
    clock = bus.writer(bus.topic<wire::ClockPubSubType>(kClock),
                       wire::clock_writer_qos(uavcov::TimeMode::realtime));
  } catch (const std::runtime_error& e) {
    std::cerr << "uavcov-inject: refused: " << e.what() << "\n";
  }
  // A UAV's state writer holds one instance, its own; this one writes several ids.
  fdds::DataWriterQos state_qos =
      wire::state_writer_qos(uavcov::TimeMode::realtime, uavcov::RadioDelivery::reliable);
  auto& limits = state_qos.resource_limits();
  limits.max_instances = 64;
  limits.max_samples = limits.max_instances * std::max(1, limits.max_samples_per_instance);
  auto* states = bus.writer(bus.topic<wire::UavStatePubSubType>(kUavState), state_qos);
  // A UAV's belief writer holds one instance, its own; this one writes several ids.
  fdds::DataWriterQos belief_qos = wire::belief_writer_qos();
  belief_qos.resource_limits().max_instances = 16;
  belief_qos.resource_limits().max_samples = 16;
  auto* beliefs = bus.writer(bus.topic<wire::BeliefSnapshotPubSubType>(kTeamBelief), belief_qos);
  if (lies) return lie(bus, liar, clock, states, beliefs, stop, seconds);
  auto* truth = bus.writer(bus.topic<wire::TruthFramePubSubType>(kTargetTruth),
                           wire::truth_writer_qos(uavcov::TimeMode::realtime));
  std::cerr << "uavcov-inject: injecting into mission " << mission << " for " << seconds << " s\n";
  long written = 0;
  const auto began = std::chrono::steady_clock::now();
  while (!stop.requested() &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count() < seconds) {
    for (auto& s : bad_states(mission)) written += states->write(&s) ? 1 : 0;
    if (clock != nullptr) {
      for (auto& c : bad_clocks(mission)) written += clock->write(&c) ? 1 : 0;
    }
    for (auto& t : bad_truth(mission)) written += truth->write(&t) ? 1 : 0;
    for (auto& b : bad_beliefs(mission)) written += beliefs->write(&b) ? 1 : 0;
    stop.doorbell().wait(0.05);
  }
  std::cerr << "uavcov-inject: wrote " << written << " malformed samples\n";
  return 0;
}
