// uavcov-inject: publishes malformed samples of the running mission on every per-tick topic a
// process reads (clock, uav_state, team_belief, target_truth): NaN, infinite, out-of-range and
// unknown-id variants, each carrying the mission's id so that it gets past the mission filter
// and must be caught by validation. The test checks that every receiver counted and dropped
// them and that the mission still completes.
//   uavcov-inject [--seconds S] [bus options]
#include "bus_options.hpp"
#include "participant.hpp"
#include "qos.hpp"
#include "stop_signal.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <boost/program_options.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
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

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3.0;
  wire::BusCommandLine bus_cli;
  po::options_description options("uavcov-inject [options]");
  options.add_options()("help,h", "show this help")(
      "seconds", po::value(&seconds)->default_value(3.0), "how long to keep injecting");
  wire::add_bus_options(options, bus_cli);
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "uavcov-inject: " << e.what() << "\n";
    return 2;
  }
  wire::StopSignal stop;
  wire::Participant bus(wire::to_bus_options(bus_cli, "injector", "uavcov-inject"));
  using namespace wire::topics;
  auto* mission_reader = bus.reader(bus.topic<wire::MissionPubSubType>(kMission),
                                    wire::mission_reader_qos(), &stop.doorbell());
  // The mission id, from the durable mission topic: bounded wait.
  std::string mission;
  const auto start = std::chrono::steady_clock::now();
  while (mission.empty() && !stop.requested() &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
    wire::Mission m;
    fdds::SampleInfo info;
    while (mission_reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) mission = m.mission_id();
    }
    if (mission.empty()) stop.doorbell().wait(0.2);
  }
  if (mission.empty()) {
    std::cerr << "uavcov-inject: no mission within 30 s\n";
    return 1;
  }
  auto* clock = bus.writer(bus.topic<wire::ClockPubSubType>(kClock),
                           wire::clock_writer_qos(uavcov::TimeMode::realtime));
  auto* states = bus.writer(bus.topic<wire::UavStatePubSubType>(kUavState),
                            wire::state_writer_qos(uavcov::TimeMode::realtime, uavcov::RadioDelivery::reliable));
  // A UAV's belief writer holds one instance, its own; this one writes several ids.
  fdds::DataWriterQos belief_qos = wire::belief_writer_qos();
  belief_qos.resource_limits().max_instances = 16;
  belief_qos.resource_limits().max_samples = 16;
  auto* beliefs = bus.writer(bus.topic<wire::BeliefSnapshotPubSubType>(kTeamBelief), belief_qos);
  auto* truth = bus.writer(bus.topic<wire::TruthFramePubSubType>(kTargetTruth),
                           wire::truth_writer_qos(uavcov::TimeMode::realtime));
  std::cerr << "uavcov-inject: injecting into mission " << mission << " for " << seconds << " s\n";
  long written = 0;
  const auto began = std::chrono::steady_clock::now();
  while (!stop.requested() &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count() < seconds) {
    for (auto& s : bad_states(mission)) written += states->write(&s) ? 1 : 0;
    for (auto& c : bad_clocks(mission)) written += clock->write(&c) ? 1 : 0;
    for (auto& t : bad_truth(mission)) written += truth->write(&t) ? 1 : 0;
    for (auto& b : bad_beliefs(mission)) written += beliefs->write(&b) ? 1 : 0;
    stop.doorbell().wait(0.05);
  }
  std::cerr << "uavcov-inject: wrote " << written << " malformed samples\n";
  return 0;
}
