#include "replay.hpp"

#include "bus.hpp"
#include "mcap_reader.hpp"
#include "recording_format.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"
#include "wire_read.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <map>
#include <memory>
#include <vector>

namespace uavcov::record {

namespace {

namespace rtps = eprosima::fastrtps::rtps;

// The first few drops of each reader are told (as DdsBus does).
constexpr int kDropsTold = 5;


struct ReaderCore {
  virtual ~ReaderCore() = default;
  std::map<std::string, std::int64_t> dropped;
  int told = 0;
  bool alive = true;
};

template <typename Wire, typename Sample>
struct TypedReaderCore final : ReaderCore {
  void take(const Wire& w, nodes::Log& log) {
    std::string why;
    auto sample = wire::read_sample(w, expect, &why);
    if (!sample) {
      ++dropped[why];
      if (told++ < kDropsTold) log.warning("dropped a malformed " + what + ": " + why);
      return;
    }
    handler(std::make_shared<const Sample>(std::move(*sample)), kRecordedWriter);
  }
  static constexpr bus::WriterId kRecordedWriter = 1;
  std::string what;
  wire::Expectations expect;
  bus::Handler<Sample> handler;
};

class ReplayReader final : public bus::Reader {
 public:
  explicit ReplayReader(std::shared_ptr<ReaderCore> core) : core_(std::move(core)) {}
  ~ReplayReader() override { core_->alive = false; }
  std::int32_t matched_writers() const override { return 1; }
  std::map<std::string, std::int64_t> dropped() const override { return core_->dropped; }

 private:
  std::shared_ptr<ReaderCore> core_;
};

// One topic of the recording: its deserializer and the readers the node made on it.
struct Feed {
  virtual ~Feed() = default;
  virtual void feed(const std::uint8_t* cdr, std::size_t size) = 0;
};

template <typename Wire, typename PubSub, typename Sample>
struct TypedFeed final : Feed {
  explicit TypedFeed(nodes::Log& l) : log(l) {}

  void feed(const std::uint8_t* cdr, std::size_t size) override {
    payload.reserve(static_cast<std::uint32_t>(size));
    std::copy(cdr, cdr + size, payload.data);
    payload.length = static_cast<std::uint32_t>(size);
    Wire w;
    if (!type.deserialize(&payload, &w)) {
      throw ReplayError(std::string("a sample on ") + type.getName() +
                        " does not decode as its type");
    }
    // A reader made by a handler of this very sample gets the next one (as on DDS).
    const auto now = readers;
    for (const auto& r : now) {
      if (r->alive) r->take(w, log);
    }
  }

  std::unique_ptr<bus::Reader> add(const char* what, const bus::ReaderOptions& options,
                                   bus::Handler<Sample> handler) {
    auto core = std::make_shared<TypedReaderCore<Wire, Sample>>();
    core->what = what;
    core->expect.mission = options.mission;
    core->handler = std::move(handler);
    readers.push_back(core);
    return std::make_unique<ReplayReader>(core);
  }

  nodes::Log& log;
  PubSub type;
  rtps::SerializedPayload_t payload;
  std::vector<std::shared_ptr<TypedReaderCore<Wire, Sample>>> readers;
};

// The bus the replayed monitor reads: its readers are fed from the recording, topic by topic.
class ReplayBus final : public bus::Bus {
 public:
  explicit ReplayBus(nodes::Log& log)
      : mission_(log), terrain_(log), clock_(log), truth_(log), state_(log), belief_(log) {}

  Feed* feed_of(const std::string& topic) {
    if (topic == wire::topics::kMission) return &mission_;
    if (topic == wire::topics::kTerrain) return &terrain_;
    if (topic == wire::topics::kClock) return &clock_;
    if (topic == wire::topics::kTargetTruth) return &truth_;
    if (topic == wire::topics::kUavState) return &state_;
    if (topic == wire::topics::kTeamBelief) return &belief_;
    return nullptr;
  }

  std::unique_ptr<bus::Writer<MissionSample>> mission_writer() override { return refuse<MissionSample>(); }
  std::unique_ptr<bus::Writer<TerrainSample>> terrain_writer() override { return refuse<TerrainSample>(); }
  std::unique_ptr<bus::Writer<ClockSample>> clock_writer(TimeMode) override { return refuse<ClockSample>(); }
  std::unique_ptr<bus::Writer<TruthSample>> truth_writer(TimeMode) override { return refuse<TruthSample>(); }
  std::unique_ptr<bus::Writer<StateSample>> state_writer(TimeMode, RadioDelivery) override {
    return refuse<StateSample>();
  }
  std::unique_ptr<bus::Writer<BeliefSample>> belief_writer() override { return refuse<BeliefSample>(); }

  std::unique_ptr<bus::Reader> read_missions(bus::Handler<MissionSample> h) override {
    return mission_.add("mission", {}, std::move(h));
  }
  std::unique_ptr<bus::Reader> read_terrain(bus::Handler<TerrainSample> h) override {
    return terrain_.add("terrain", {}, std::move(h));
  }
  std::unique_ptr<bus::Reader> read_clock(const bus::ReaderOptions& o,
                                          bus::Handler<ClockSample> h) override {
    return clock_.add("clock sample", o, std::move(h));
  }
  std::unique_ptr<bus::Reader> read_truth(const bus::ReaderOptions& o,
                                          bus::Handler<TruthSample> h) override {
    return truth_.add("truth frame", o, std::move(h));
  }
  // Lost writers are not recorded: the monitor does not listen for them.
  std::unique_ptr<bus::Reader> read_states(const bus::ReaderOptions& o,
                                           bus::Handler<StateSample> h, bus::LostHandler) override {
    return state_.add("UAV state", o, std::move(h));
  }
  std::unique_ptr<bus::Reader> read_beliefs(const bus::ReaderOptions& o,
                                            bus::Handler<BeliefSample> h) override {
    return belief_.add("belief snapshot", o, std::move(h));
  }

 private:
  template <typename Sample>
  [[noreturn]] std::unique_ptr<bus::Writer<Sample>> refuse() {
    throw std::logic_error("a replay carries only the recording: its monitor writes nothing");
  }

  TypedFeed<wire::Mission, wire::MissionPubSubType, MissionSample> mission_;
  TypedFeed<wire::TerrainGrid, wire::TerrainGridPubSubType, TerrainSample> terrain_;
  TypedFeed<wire::Clock, wire::ClockPubSubType, ClockSample> clock_;
  TypedFeed<wire::TruthFrame, wire::TruthFramePubSubType, TruthSample> truth_;
  TypedFeed<wire::UavState, wire::UavStatePubSubType, StateSample> state_;
  TypedFeed<wire::BeliefSnapshot, wire::BeliefSnapshotPubSubType, BeliefSample> belief_;
};

// The progress lines of a replay would tell recorded wall times: not shown.
class WithoutProgress final : public nodes::Log {
 public:
  explicit WithoutProgress(nodes::Log& log) : log_(log) {}
  void write(nodes::Level level, std::string_view line) override {
    if (level != nodes::Level::progress) log_.write(level, line);
  }

 private:
  nodes::Log& log_;
};

template <typename T>
T number(const std::map<std::string, std::string>& info, const char* key,
         const std::filesystem::path& file) {
  const auto it = info.find(key);
  T value{};
  if (it == info.end() ||
      std::from_chars(it->second.data(), it->second.data() + it->second.size(), value).ec !=
          std::errc()) {
    throw ReplayError(file.string() + ": metadata " + kInfoName + " has no number " + key);
  }
  return value;
}

NodeEvent event_of(const mcap::MessageView& m, const std::filesystem::path& file) {
  const nlohmann::json j = nlohmann::json::parse(m.data, m.data + m.size, nullptr, false);
  if (j.is_object() && j.contains("event") && j["event"].is_string()) {
    const std::string e = j["event"];
    if (e == "start") return NodeEvent::start;
    if (e == "poll") return NodeEvent::poll;
    if (e == "stop") return NodeEvent::stop;
  }
  throw ReplayError(file.string() + ": message " + std::to_string(m.sequence) + " on " +
                    kEventsTopic + " is no monitor event");
}

}  // namespace

ReplayResult replay_recording(const std::filesystem::path& file, nodes::Log& log) {
  mcap::Reader reader(file);
  WithoutProgress quiet(log);
  nodes::ManualTimebase time;
  ReplayBus bus(quiet);
  std::optional<nodes::MonitorNode> node;
  std::uint64_t origin = 0;
  std::optional<std::uint16_t> events_channel;
  std::map<std::uint16_t, Feed*> feeds;
  ReplayResult result;

  // The metadata record comes first: it configures the node.
  const auto make_node = [&] {
    const auto info = reader.metadata().find(kInfoName);
    if (info == reader.metadata().end() || info->second.count(kFormatKey) == 0 ||
        info->second.at(kFormatKey) != kFormat) {
      throw ReplayError(file.string() + ": not a uavcov recording (no metadata " + kInfoName +
                        " of format " + kFormat + " before its first message)");
    }
    origin = number<std::uint64_t>(info->second, kOriginKey, file);
    nodes::MonitorConfig config;
    config.finish_grace = number<double>(info->second, kFinishGraceKey, file);
    config.progress_period = number<double>(info->second, kProgressPeriodKey, file);
    const auto runner = info->second.find(kRunnerKey);
    if (runner != info->second.end()) config.runner = runner->second;
    node.emplace(config, bus, time, quiet);
  };

  reader.read([&](const mcap::MessageView& m) {
    if (!node) make_node();
    if (node->done()) return;  // the live monitor had stopped reading
    if (m.log_time < origin) {
      throw ReplayError(file.string() + ": a message logged before the recording began");
    }
    time.advance_to(monitor_seconds(m.log_time, origin));
    const mcap::Channel& channel = reader.channels().at(m.channel);
    if (!events_channel && channel.topic == kEventsTopic) events_channel = m.channel;
    if (events_channel && m.channel == *events_channel) {
      ++result.events;
      switch (event_of(m, file)) {
        case NodeEvent::start: node->start(); break;
        case NodeEvent::poll: node->poll(); break;
        case NodeEvent::stop: node->stop(); break;
      }
      return;
    }
    auto feed = feeds.find(m.channel);
    if (feed == feeds.end()) {
      const auto schema = reader.schemas().find(channel.schema_id);
      if (channel.message_encoding != kMessageEncoding || schema == reader.schemas().end() ||
          schema->second.encoding != kSchemaEncoding) {
        throw ReplayError(file.string() + ": channel " + channel.topic + " is not " +
                          kMessageEncoding + " with an " + kSchemaEncoding + " schema");
      }
      Feed* f = bus.feed_of(channel.topic);
      if (f == nullptr) throw ReplayError(file.string() + ": unknown topic " + channel.topic);
      feed = feeds.emplace(m.channel, f).first;
    }
    ++result.samples;
    try {
      feed->second->feed(m.data, m.size);
    } catch (const ReplayError& e) {
      throw ReplayError(file.string() + ": message " + std::to_string(m.sequence) + " on " +
                        channel.topic + ": " + e.what());
    }
  });
  result.complete_file = reader.complete();
  if (!node) throw ReplayError(file.string() + ": the recording holds no message");
  if (result.events == 0) {
    throw ReplayError(file.string() + ": no monitor events on " + kEventsTopic +
                      ": not a recording of uavcov-monitor");
  }
  if (!node->done()) node->stop();  // a recording cut short: the report of what it holds
  if (node->mission() != nullptr) result.mission_id = node->mission()->mission_id;
  result.report = node->report(node->ended_at());
  return result;
}

}  // namespace uavcov::record
