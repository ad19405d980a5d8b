#include "dds_bus.hpp"

#include "dds_time.hpp"
#include "lost_writer_watch.hpp"
#include "qos.hpp"
#include "terrain_wire.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"
#include "wire_convert.hpp"
#include "wire_read.hpp"

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

namespace uavcov::wire {

namespace dds = eprosima::fastdds::dds;

namespace {

// Set while handlers run on a middleware receive thread (on-arrival readers): what they may not
// do there (make or destroy entities, flush) is refused.
thread_local bool t_on_receive_thread = false;

// The first few drops of each reader are told; one kind flooding must not hide another.
constexpr int kDropsTold = 5;

// A writer's GUID as a WriterId (bus.hpp): the upper half hashes its participant's GUID prefix
// (FNV-1a), the lower half is its entity id, so writers of one process share the upper half.
bus::WriterId writer_id(const dds::InstanceHandle_t& handle) {
  std::uint32_t prefix = 2166136261u;
  for (std::size_t i = 0; i < 12; ++i) {
    prefix ^= handle.value[i];
    prefix *= 16777619u;
  }
  std::uint32_t entity = 0;
  for (std::size_t i = 12; i < 16; ++i) entity = (entity << 8) | handle.value[i];
  return (static_cast<bus::WriterId>(prefix == 0 ? 1 : prefix) << 32) | entity;
}

// On a secured bus, a sample that speaks for a UAV (its state, its belief) must come from a
// participant holding that UAV's certificate (security.hpp, identity_key): another UAV's
// certificate may write the topic, but not as this id.
constexpr const char* kNotItsCertificate = "id not its writer's certificate";

std::optional<UavId> claimed_uav(const StateSample& s) { return s.state.uav; }
std::optional<UavId> claimed_uav(const BeliefSample& s) { return s.snapshot.uav; }
template <typename Sample>
std::optional<UavId> claimed_uav(const Sample&) {
  return std::nullopt;
}

// The policy of an incompatible-QoS status, as docs/interop.md names it.
std::string policy_name(dds::QosPolicyId_t id) {
  switch (id) {
    case dds::DURABILITY_QOS_POLICY_ID: return "durability";
    case dds::DEADLINE_QOS_POLICY_ID: return "deadline";
    case dds::LATENCYBUDGET_QOS_POLICY_ID: return "latency budget";
    case dds::OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case dds::LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case dds::RELIABILITY_QOS_POLICY_ID: return "reliability";
    case dds::DESTINATIONORDER_QOS_POLICY_ID: return "destination order";
    case dds::PARTITION_QOS_POLICY_ID: return "partition";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID: return "data representation";
    case dds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID: return "type consistency";
    case dds::DISABLEPOSITIVEACKS_QOS_POLICY_ID: return "disable positive acks";
    default: return "policy " + std::to_string(static_cast<int>(id));
  }
}

std::string signed_count(std::int32_t n) {
  char text[16];
  std::snprintf(text, sizeof text, "%+d", static_cast<int>(n));
  return text;
}

// A writer's news from discovery, for the log (writers are otherwise listener-free).
class WriterNews final : public dds::DataWriterListener {
 public:
  WriterNews(std::string topic, nodes::Log& log) : topic_(std::move(topic)), log_(log) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    log_.debug("writer on " + topic_ + ": " + std::to_string(s.current_count) +
               " readers matched (" + signed_count(s.current_count_change) + ")");
  }
  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& s) override {
    log_.warning("a reader of " + topic_ + " requests QoS our writer does not offer (" +
                 policy_name(s.last_policy_id) + "): not matched (docs/interop.md)");
  }

 private:
  std::string topic_;
  nodes::Log& log_;
};


}  // namespace

struct DdsBus::Core : dds::DataReaderListener {
  Core(DdsBus& b, std::string t, std::string w, bool arrival)
      : bus(b), topic(std::move(t)), what(std::move(w)), on_arrival(arrival) {}

  // Takes every pending sample and hands it over; under the bus's lock.
  virtual void drain() = 0;

  void on_data_available(dds::DataReader*) override {
    if (detached.load()) return;
    if (on_arrival) {
      std::unique_lock<std::mutex> guard(bus.lock_, std::try_to_lock);
      if (guard.owns_lock()) {
        if (detached.load()) return;
        t_on_receive_thread = true;
        drain();
        if (bus.after_arrival_) bus.after_arrival_();
        t_on_receive_thread = false;
        return;
      }
    }
    bus.doorbell_.ring();  // the main thread takes them in spin()
  }
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus&) override {
    bus.doorbell_.ring();
  }
  void on_subscription_matched(dds::DataReader* r, const dds::SubscriptionMatchedStatus& s) override {
    const std::string name = r != nullptr && r == presence ? topics::kUavPresence : topic;
    bus.log_.debug("reader on " + name + ": " + std::to_string(s.current_count) +
                   " writers matched (" + signed_count(s.current_count_change) + ")");
    bus.doorbell_.ring();
  }
  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& s) override {
    bus.log_.warning("a writer of " + topic + " offers QoS our reader does not accept (" +
                     policy_name(s.last_policy_id) + "): not matched (docs/interop.md)");
  }

  bool tapped() const { return static_cast<bool>(bus.tap_); }
  void tap(const DdsBus::WireSample& sample) const { bus.tap_(sample); }

  void drop(const std::string& why) {
    ++dropped[why];
    const std::string line = "dropped a malformed " + what + ": " + why;
    if (told++ < kDropsTold) {
      bus.log_.warning(line);
    } else {
      bus.log_.debug(line);
    }
  }

  DdsBus& bus;
  std::string topic;
  std::string what;  // "clock sample", "UAV state": in messages
  bool on_arrival;
  std::atomic<bool> detached{false};
  dds::DataReader* reader = nullptr;
  // The state topic's companion on topics::kUavPresence, whose liveliness tells lost writers.
  dds::DataReader* presence = nullptr;
  std::map<std::string, std::int64_t> dropped;
  int told = 0;
};

namespace {

template <typename Wire, typename PubSub, typename Sample>
struct TypedCore final : DdsBus::Core {
  using Core::Core;

  void drain() override {
    Wire& w = wire_sample;
    dds::SampleInfo info;
    while (!detached.load() && reader->take_next_sample(&w, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        // A keyed instance without writers, or disposed: its writer is gone.
        if (on_lost && info.instance_state != dds::ALIVE_INSTANCE_STATE) {
          const auto it = writers.find(info.instance_handle);
          if (it != writers.end()) on_lost(it->second);
        }
        continue;
      }
      // A UAV state whose writer is gone already (a dead process's last pose) is no news.
      if (on_lost && info.instance_state != dds::ALIVE_INSTANCE_STATE) continue;
      if (tapped()) hand_to_tap(w, info);
      std::string why;
      auto sample = read_sample(w, expect, &why);
      if (!sample) {
        drop(why);
        continue;
      }
      if (const auto uav = claimed_uav(*sample); uav && !bus.certified(*uav, info.publication_handle)) {
        drop(kNotItsCertificate);
        continue;
      }
      const bus::WriterId writer = writer_id(info.publication_handle);
      if (on_lost) writers[info.instance_handle] = writer;
      on_sample(std::make_shared<const Sample>(std::move(*sample)), writer);
    }
    if (presence != nullptr) drop_presence_samples(w, info);
    if (on_lost && !detached.load()) {
      const auto lost = watch.poll(presence != nullptr ? *presence : *reader);
      if (lost) report_lost(writer_id(*lost));
    }
  }

  // The presence topic carries no samples; a peer that writes some gets them dropped and counted.
  void drop_presence_samples(Wire& w, dds::SampleInfo& info) {
    while (!detached.load() && presence->take_next_sample(&w, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) drop("a sample on uavcov/uav_presence, which carries none");
    }
  }

  // A lost presence writer is its participant's state writer lost: the nodes know writers by the
  // states they sent (bus::participant_of tells the process).
  void report_lost(bus::WriterId lost) {
    if (presence == nullptr) {
      on_lost(lost);
      return;
    }
    std::set<bus::WriterId> of_process;
    for (const auto& [instance, writer] : writers) {
      if (bus::participant_of(writer) == bus::participant_of(lost)) of_process.insert(writer);
    }
    for (const bus::WriterId writer : of_process) on_lost(writer);
  }

  // Serialized again with the type's own serializer: the bytes the writer sent.
  void hand_to_tap(Wire& w, const dds::SampleInfo& info) {
    payload.reserve(type.getSerializedSizeProvider(&w)());
    if (!type.serialize(&w, &payload)) return;
    tap({topic.c_str(), type.getName(), payload.data, payload.length,
         static_cast<std::int64_t>(info.source_timestamp.to_ns())});
  }

  PubSub type;
  // Taken into again and again (drains run under the bus's lock, one at a time): deserializing
  // into the buffers of the last sample allocates nothing where a fresh one allocated every
  // sequence and string of it, a few hundred allocations a tick in each lockstep UAV at N = 64.
  Wire wire_sample;
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  bus::Handler<Sample> on_sample;
  bus::LostHandler on_lost;  // the state topic only
  Expectations expect;
  LostWriterWatch watch;
  std::map<dds::InstanceHandle_t, bus::WriterId> writers;  // of each instance, when last heard
};

class DdsReader final : public bus::Reader {
 public:
  DdsReader(std::shared_ptr<DdsBus::Core> core, std::function<void()> retire)
      : core_(std::move(core)), retire_(std::move(retire)) {}
  ~DdsReader() override { retire_(); }

  std::int32_t matched_writers() const override {
    dds::SubscriptionMatchedStatus status;
    core_->reader->get_subscription_matched_status(status);
    return status.current_count;
  }
  std::map<std::string, std::int64_t> dropped() const override { return core_->dropped; }

 private:
  std::shared_ptr<DdsBus::Core> core_;
  std::function<void()> retire_;
};

template <typename Wire, typename Sample>
class DdsWriter final : public bus::Writer<Sample> {
 public:
  // `presence`: the state writer's companion on topics::kUavPresence, which carries its
  // liveliness (qos.cpp); null for the other topics.
  DdsWriter(DdsBus& bus, Participant& p, dds::DataWriter* w, std::unique_ptr<WriterNews> news,
            dds::DataWriter* presence = nullptr)
      : bus_(bus), participant_(p), writer_(w), presence_(presence), news_(std::move(news)),
        may_block_(w->get_qos().history().kind == dds::KEEP_ALL_HISTORY_QOS &&
                   w->get_qos().reliability().kind == dds::RELIABLE_RELIABILITY_QOS) {}
  ~DdsWriter() override {
    participant_.publisher()->delete_datawriter(writer_);
    if (presence_ != nullptr) participant_.publisher()->delete_datawriter(presence_);
  }

  using bus::Writer<Sample>::write;
  void write(const Sample& sample) override {
    if (t_on_receive_thread && may_block_) {
      // Kept alive until the main thread writes it; a write made here needs no copy on the heap.
      auto handed = std::make_shared<Wire>(to_wire(sample));
      bus_.hand_over_write([writer = writer_, handed] { writer->write(handed.get()); });
      return;
    }
    Wire w = to_wire(sample);
    writer_->write(&w);
    // Every write keeps the writer alive (bus.hpp), but asserting costs timer wake-ups: a few
    // times a lease is enough.
    if (presence_ != nullptr) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_presence_) assert_presence(now);
    }
  }
  std::int32_t matched_readers() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  void assert_alive() override {
    if (presence_ != nullptr) {
      assert_presence(std::chrono::steady_clock::now());
    } else {
      writer_->assert_liveliness();
    }
  }
  void flush(double seconds) override {
    if (t_on_receive_thread) {
      throw std::logic_error("flushing a writer inside an on-arrival handler (bus.hpp)");
    }
    writer_->wait_for_acknowledgments(to_duration(seconds));
  }

 private:
  void assert_presence(std::chrono::steady_clock::time_point now) {
    presence_->assert_liveliness();
    next_presence_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(bus::kLivelinessLease /
                                                             bus::kAssertionsPerLease));
  }

  DdsBus& bus_;
  Participant& participant_;
  dds::DataWriter* writer_;
  dds::DataWriter* presence_;
  std::chrono::steady_clock::time_point next_presence_{};
  std::unique_ptr<WriterNews> news_;  // the writer's listener: deleted after the writer
  bool may_block_;  // a full history waits for acknowledgements (keep all, reliable)
};

QosSizing sizing_of(const bus::ReaderOptions& o) { return {o.uavs, o.targets}; }

}  // namespace

DdsBus::DdsBus(const BusOptions& options, Doorbell& doorbell, nodes::Log& log)
    : participant_(options),
      profiles_(options.profile_file.empty() ? TopicProfiles()
                                             : TopicProfiles::load(options.profile_file)),
      doorbell_(doorbell),
      log_(log),
      security_dir_(options.security_dir) {}

bool DdsBus::certified(UavId uav, const dds::InstanceHandle_t& writer) {
  if (security_dir_.empty()) return true;
  auto it = uav_keys_.find(uav);
  if (it == uav_keys_.end()) {
    it = uav_keys_.emplace(uav, identity_key(security_dir_, "uav" + std::to_string(uav))).first;
  }
  for (std::size_t i = 0; i < it->second.size(); ++i) {
    if (writer.value[i] != it->second[i]) return false;
  }
  return true;
}

DdsBus::~DdsBus() {
  // First the entities, so that no listener is called any more; then the listeners go.
  participant_.participant()->delete_contained_entities();
}

void DdsBus::refuse_on_receive_thread(const char* what) const {
  if (t_on_receive_thread) {
    throw std::logic_error(std::string(what) + " inside an on-arrival handler (bus.hpp)");
  }
}

void DdsBus::hand_over_write(std::function<void()> write) {
  handed_over_.push_back(std::move(write));
  doorbell_.ring();
}

void DdsBus::run_handed_over_writes() {
  // A write may block (that is why it was handed over): the receive threads, which never wait
  // for the lock, go on meanwhile.
  std::vector<std::function<void()>> writes;
  writes.swap(handed_over_);
  for (const auto& write : writes) write();
}

void DdsBus::spin(double seconds, std::uint64_t rings) {
  doorbell_.wait_for_rings(rings, seconds);
  std::lock_guard<std::mutex> guard(lock_);
  run_handed_over_writes();
  const std::vector<std::shared_ptr<Core>> readers = readers_;  // handlers may add or retire some
  for (const auto& r : readers) {
    if (!r->detached.load()) r->drain();
  }
  delete_retired();
}

void DdsBus::delete_retired() {
  for (const auto& r : retired_) {
    participant_.subscriber()->delete_datareader(r->reader);
    if (r->presence != nullptr) participant_.subscriber()->delete_datareader(r->presence);
    detached_.push_back(r);
  }
  retired_.clear();
}

template <typename Wire, typename PubSub, typename Sample>
std::unique_ptr<bus::Reader> DdsBus::make_reader(const char* topic, const char* what,
                                                 const dds::DataReaderQos& qos,
                                                 const bus::ReaderOptions& options,
                                                 bus::Handler<Sample> on_sample,
                                                 bus::LostHandler on_lost,
                                                 const dds::DataReaderQos* presence) {
  refuse_on_receive_thread("making a reader");
  auto core = std::make_shared<TypedCore<Wire, PubSub, Sample>>(*this, topic, what, options.on_arrival);
  core->on_sample = std::move(on_sample);
  core->on_lost = std::move(on_lost);
  core->expect.mission = options.mission;
  core->expect.only_frame_of = options.only_frame_of;
  // The reader exists (and its listener may be called) before create_datareader returns.
  readers_.push_back(core);
  dds::DataReaderQos q = qos;
  profiles_.apply(topic, *participant_.subscriber(), q);
  core->reader = participant_.reader(participant_.topic<PubSub>(topic), q, core.get());
  if (presence != nullptr) {
    dds::DataReaderQos pq = *presence;
    profiles_.apply(topics::kUavPresence, *participant_.subscriber(), pq);
    try {
      core->presence =
          participant_.reader(participant_.topic<PubSub>(topics::kUavPresence), pq, core.get());
    } catch (...) {
      core->detached.store(true);
      participant_.subscriber()->delete_datareader(core->reader);
      readers_.pop_back();
      detached_.push_back(core);
      throw;
    }
  }
  std::weak_ptr<Core> weak = core;
  return std::make_unique<DdsReader>(core, [this, weak] {
    const auto c = weak.lock();
    if (!c) return;
    c->detached.store(true);
    readers_.erase(std::remove(readers_.begin(), readers_.end(), c), readers_.end());
    retired_.push_back(c);
  });
}

template <typename Wire, typename PubSub, typename Sample>
std::unique_ptr<bus::Writer<Sample>> DdsBus::make_writer(const char* topic,
                                                         const dds::DataWriterQos& qos) {
  refuse_on_receive_thread("making a writer");
  dds::DataWriterQos q = qos;
  profiles_.apply(topic, *participant_.publisher(), q);
  auto news = std::make_unique<WriterNews>(topic, log_);
  dds::DataWriter* w = participant_.writer(participant_.topic<PubSub>(topic), q, news.get());
  return std::make_unique<DdsWriter<Wire, Sample>>(*this, participant_, w, std::move(news));
}

std::unique_ptr<bus::Writer<MissionSample>> DdsBus::mission_writer() {
  return make_writer<wire::Mission, wire::MissionPubSubType, MissionSample>(topics::kMission,
                                                                            mission_writer_qos());
}

std::unique_ptr<bus::Writer<TerrainSample>> DdsBus::terrain_writer() {
  return make_writer<wire::TerrainGrid, wire::TerrainGridPubSubType, TerrainSample>(
      topics::kTerrain, terrain_writer_qos());
}

std::unique_ptr<bus::Writer<ClockSample>> DdsBus::clock_writer(TimeMode mode) {
  return make_writer<wire::Clock, wire::ClockPubSubType, ClockSample>(topics::kClock,
                                                                      clock_writer_qos(mode));
}

std::unique_ptr<bus::Writer<TruthSample>> DdsBus::truth_writer(TimeMode mode) {
  return make_writer<wire::TruthFrame, wire::TruthFramePubSubType, TruthSample>(
      topics::kTargetTruth, truth_writer_qos(mode));
}

std::unique_ptr<bus::Writer<StateSample>> DdsBus::state_writer(TimeMode mode,
                                                              RadioDelivery delivery) {
  refuse_on_receive_thread("making a writer");
  dds::DataWriterQos q = state_writer_qos(mode, delivery);
  profiles_.apply(topics::kUavState, *participant_.publisher(), q);
  dds::DataWriterQos presence_q = presence_writer_qos();
  profiles_.apply(topics::kUavPresence, *participant_.publisher(), presence_q);
  auto news = std::make_unique<WriterNews>(topics::kUavState, log_);
  dds::DataWriter* w =
      participant_.writer(participant_.topic<wire::UavStatePubSubType>(topics::kUavState), q,
                          news.get());
  // Of the state's type, though it carries none: no type of its own on the wire.
  dds::DataWriter* presence = nullptr;
  try {
    presence = participant_.writer(
        participant_.topic<wire::UavStatePubSubType>(topics::kUavPresence), presence_q);
  } catch (...) {
    participant_.publisher()->delete_datawriter(w);
    throw;
  }
  return std::make_unique<DdsWriter<wire::UavState, StateSample>>(*this, participant_, w,
                                                                  std::move(news), presence);
}

std::unique_ptr<bus::Writer<BeliefSample>> DdsBus::belief_writer() {
  return make_writer<wire::BeliefSnapshot, wire::BeliefSnapshotPubSubType, BeliefSample>(
      topics::kTeamBelief, belief_writer_qos());
}

std::unique_ptr<bus::Reader> DdsBus::read_missions(bus::Handler<MissionSample> on_sample) {
  return make_reader<wire::Mission, wire::MissionPubSubType, MissionSample>(
      topics::kMission, "mission", mission_reader_qos(), {}, std::move(on_sample), {});
}

std::unique_ptr<bus::Reader> DdsBus::read_terrain(bus::Handler<TerrainSample> on_sample) {
  return make_reader<wire::TerrainGrid, wire::TerrainGridPubSubType, TerrainSample>(
      topics::kTerrain, "terrain", terrain_reader_qos(), {}, std::move(on_sample), {});
}

std::unique_ptr<bus::Reader> DdsBus::read_clock(const bus::ReaderOptions& options,
                                                bus::Handler<ClockSample> on_sample) {
  return make_reader<wire::Clock, wire::ClockPubSubType, ClockSample>(
      topics::kClock, "clock sample", clock_reader_qos(options.mode), options,
      std::move(on_sample), {});
}

std::unique_ptr<bus::Reader> DdsBus::read_truth(const bus::ReaderOptions& options,
                                                bus::Handler<TruthSample> on_sample) {
  return make_reader<wire::TruthFrame, wire::TruthFramePubSubType, TruthSample>(
      topics::kTargetTruth, "truth frame", truth_reader_qos(options.mode), options,
      std::move(on_sample), {});
}

std::unique_ptr<bus::Reader> DdsBus::read_states(const bus::ReaderOptions& options,
                                                 bus::Handler<StateSample> on_sample,
                                                 bus::LostHandler on_lost) {
  const dds::DataReaderQos qos =
      options.every_sample ? monitor_state_reader_qos(sizing_of(options), options.states)
                           : state_reader_qos(options.mode, sizing_of(options), options.states);
  // Lost writers are watched whether or not the node listens for them (the liveliness status,
  // of the presence topic).
  if (!on_lost) on_lost = [](bus::WriterId) {};
  const dds::DataReaderQos presence = presence_reader_qos(sizing_of(options));
  return make_reader<wire::UavState, wire::UavStatePubSubType, StateSample>(
      topics::kUavState, "UAV state", qos, options, std::move(on_sample), std::move(on_lost),
      &presence);
}

std::unique_ptr<bus::Reader> DdsBus::read_beliefs(const bus::ReaderOptions& options,
                                                  bus::Handler<BeliefSample> on_sample) {
  return make_reader<wire::BeliefSnapshot, wire::BeliefSnapshotPubSubType, BeliefSample>(
      topics::kTeamBelief, "belief snapshot", belief_reader_qos(sizing_of(options)), options,
      std::move(on_sample), {});
}

}  // namespace uavcov::wire
