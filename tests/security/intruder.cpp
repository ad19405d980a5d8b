// uavcov-intruder: a participant that is not (or pretends not to be) part of the team, for the
// security tests. It listens on every uavcov topic and, with --inject, publishes fake clock
// samples carrying a camera frame for UAV 1 (camera frames travel inside the clock); at the end
// it prints what it matched and received, so a test can tell a sealed bus (nothing) from an
// open one. With --write TOPIC it only tries to create a writer on that topic, to see the
// permissions refuse it.
//   uavcov-intruder [--security DIR --as IDENTITY] [--inject] [--wait S]
//   uavcov-intruder --security DIR --as uav1 --write clock
#include "bus_options.hpp"
#include "participant.hpp"
#include "qos.hpp"
#include "stop_signal.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <boost/program_options.hpp>

#include <atomic>
#include <chrono>
#include <iostream>
#include <map>
#include <string>

namespace fdds = eprosima::fastdds::dds;
namespace po = boost::program_options;
namespace wire = uavcov::wire;
namespace topics = uavcov::wire::topics;

namespace {

constexpr int kExitRefused = 4;  // --write: the permissions refused the writer

constexpr double kInjectPeriod = 0.02;  // seconds between fake clock samples

// The intruder's own fake clock writer and clock reader match each other inside the process
// (intraprocess delivery), which says nothing about the bus: matches and samples are counted
// only when they come from another participant (another GUID prefix).
class RemoteCounter : public fdds::DataReaderListener, public fdds::DataWriterListener {
 public:
  explicit RemoteCounter(uavcov::wire::Doorbell& bell) : bell_(bell) {}
  // Before any entity that has this listener exists.
  void set_own(const eprosima::fastrtps::rtps::GuidPrefix_t& own) { own_ = own; }

  bool remote(const fdds::InstanceHandle_t& h) const {
    eprosima::fastrtps::rtps::GUID_t guid;
    eprosima::fastrtps::rtps::iHandle2GUID(guid, h);
    return guid.guidPrefix != own_;
  }
  void on_data_available(fdds::DataReader*) override { bell_.ring(); }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change > 0 && remote(s.last_publication_handle)) ++writers_matched;
  }
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    if (s.current_count_change > 0 && remote(s.last_subscription_handle)) ++readers_matched;
  }

  std::atomic<int> writers_matched{0};  // remote writers our readers matched
  std::atomic<int> readers_matched{0};  // remote readers our fake writer matched

 private:
  eprosima::fastrtps::rtps::GuidPrefix_t own_;
  uavcov::wire::Doorbell& bell_;
};

// Takes and counts every remote sample a reader holds (none when it is null: the identity's
// permissions refused the reader).
template <typename Sample>
int take_all(fdds::DataReader* reader, Sample& sample, const RemoteCounter& counter) {
  int n = 0;
  fdds::SampleInfo info;
  while (reader != nullptr && reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data && counter.remote(info.publication_handle)) ++n;
  }
  return n;
}

// A reader, or null when the permissions refuse it (a foreign `world` may not read missions).
fdds::DataReader* try_reader(uavcov::wire::Participant& bus, fdds::Topic* topic,
                             const fdds::DataReaderQos& qos, fdds::DataReaderListener* listener) {
  try {
    return bus.reader(topic, qos, listener);
  } catch (const std::runtime_error& e) {
    std::cout << "intruder: " << e.what() << std::endl;
    return nullptr;
  }
}

// --write TOPIC: create the writer the permissions may refuse.
int try_writer(wire::Participant& bus, const std::string& topic) {
  const auto mode = uavcov::TimeMode::lockstep;
  try {
    if (topic == "mission") {
      bus.writer(bus.topic<wire::MissionPubSubType>(topics::kMission), wire::mission_writer_qos());
    } else if (topic == "clock") {
      bus.writer(bus.topic<wire::ClockPubSubType>(topics::kClock), wire::clock_writer_qos(mode));
    } else if (topic == "uav_state") {
      bus.writer(bus.topic<wire::UavStatePubSubType>(topics::kUavState),
                 wire::state_writer_qos(mode, uavcov::RadioDelivery::reliable));
    } else {
      std::cerr << "uavcov-intruder: --write takes mission, clock or uav_state\n";
      return 2;
    }
  } catch (const std::runtime_error& e) {
    std::cout << "intruder: refused: " << e.what() << std::endl;
    return kExitRefused;
  }
  std::cout << "intruder: writer on " << topic << " created" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  wire::StopSignal stop;  // first: before any thread exists
  wire::BusCommandLine bus_cli;
  std::string identity;
  std::string write_topic;
  bool inject = false;
  double wait_s = 60;
  po::options_description options("uavcov-intruder [options]");
  options.add_options()
      ("help,h", "show this help")
      ("as", po::value(&identity), "with --security: the identity whose files to use")
      ("inject", po::bool_switch(&inject),
       "publish fake clock samples with a camera frame for UAV 1")
      ("write", po::value(&write_topic), "only try to create a writer on this topic")
      ("wait", po::value(&wait_s)->default_value(60), "listen at most this many seconds");
  wire::add_bus_options(options, bus_cli);
  wire::BusOptions bus_options;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(vm);
    if (!bus_cli.security_dir.empty() && identity.empty()) {
      throw po::error("--security needs --as IDENTITY");
    }
    if (!(wait_s > 0)) throw po::error("--wait must be positive");
    bus_options = wire::to_bus_options(bus_cli, identity, "uavcov-intruder");
  } catch (const std::exception& e) {
    std::cerr << "uavcov-intruder: " << e.what() << "\n";
    return 2;
  }
  try {
    RemoteCounter counter(stop.doorbell());  // before the bus: it outlives every entity
    wire::Participant bus(bus_options);
    if (!write_topic.empty()) return try_writer(bus, write_topic);

    const auto mode = uavcov::TimeMode::lockstep;
    const wire::QosSizing sizing;
    counter.set_own(bus.participant()->guid().guidPrefix);
    auto* mission = try_reader(bus, bus.topic<wire::MissionPubSubType>(topics::kMission),
                               wire::mission_reader_qos(), &counter);
    auto* terrain = try_reader(bus, bus.topic<wire::TerrainGridPubSubType>(topics::kTerrain),
                               wire::terrain_reader_qos(), &counter);
    auto* clock = try_reader(bus, bus.topic<wire::ClockPubSubType>(topics::kClock),
                             wire::clock_reader_qos(mode), &counter);
    auto* state = try_reader(bus, bus.topic<wire::UavStatePubSubType>(topics::kUavState),
                             wire::state_reader_qos(mode, sizing, uavcov::RadioDelivery::reliable), &counter);
    auto* belief = try_reader(bus, bus.topic<wire::BeliefSnapshotPubSubType>(topics::kTeamBelief),
                              wire::belief_reader_qos(sizing), &counter);
    auto* truth = try_reader(bus, bus.topic<wire::TruthFramePubSubType>(topics::kTargetTruth),
                             wire::truth_reader_qos(mode), &counter);
    fdds::DataWriter* fake = nullptr;
    if (inject) {
      fake = bus.writer(bus.topic<wire::ClockPubSubType>(topics::kClock),
                        wire::clock_writer_qos(mode), &counter);
    }
    std::cout << "intruder: ready" << std::endl;

    std::map<std::string, int> received;
    std::string mission_id = "intruder";
    unsigned long long tick = 0;
    int published = 0;
    using SteadyClock = std::chrono::steady_clock;
    const auto period = std::chrono::duration<double>(kInjectPeriod);
    const auto deadline = SteadyClock::now() + std::chrono::duration<double>(wait_s);
    auto next_frame = SteadyClock::now();
    while (!stop.requested() && SteadyClock::now() < deadline) {
      stop.doorbell().wait(kInjectPeriod);
      wire::Mission m;
      fdds::SampleInfo info;
      while (mission != nullptr &&
             mission->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || !counter.remote(info.publication_handle)) continue;
        ++received["mission"];
        mission_id = m.mission_id();
      }
      wire::Clock c;
      while (clock != nullptr && clock->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || !counter.remote(info.publication_handle)) continue;
        ++received["clock"];
        tick = c.tick();
      }
      wire::TerrainGrid t;
      received["terrain"] += take_all(terrain, t, counter);
      wire::UavState s;
      received["uav_state"] += take_all(state, s, counter);
      wire::BeliefSnapshot b;
      received["team_belief"] += take_all(belief, b, counter);
      wire::TruthFrame g;
      received["target_truth"] += take_all(truth, g, counter);
      if (fake != nullptr && SteadyClock::now() >= next_frame) {
        next_frame = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(period);
        // What UAV 1 would take for its next tick: target 1 seen where it is not.
        wire::CameraFrame frame;
        frame.uav_id(1);
        frame.tick(tick + 1);
        wire::Observation o;
        o.target_id(1);
        o.position_m().x(50);
        o.position_m().y(50);
        frame.seen().push_back(o);
        wire::Clock fake_clock;
        fake_clock.mission_id(mission_id);
        fake_clock.tick(tick + 1);
        fake_clock.frames().push_back(frame);
        if (fake->write(&fake_clock)) ++published;
      }
    }
    const int matches = counter.writers_matched;
    const int fake_matches = counter.readers_matched;  // remote clock readers (UAVs, monitor)
    int samples = 0;
    std::string detail;
    for (const auto& [name, n] : received) {
      samples += n;
      if (n > 0) detail += " " + name + "=" + std::to_string(n);
    }
    std::cout << "intruder: matched " << matches << " samples " << samples << " fake_readers "
              << fake_matches << " published " << published << detail << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "uavcov-intruder: " << e.what() << "\n";
    return 1;
  }
}
