#include "qos.hpp"

#include "topics.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace uavcov::wire {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

// Every topic is reliable and TRANSIENT_LOCAL. Durability is what late joiners need on the
// mission, terrain, state and belief topics; on the per-tick topics it covers the asymmetry of
// discovery (a reader whose side of the match completes after the writer's still gets what was
// written in between) and, measured on Fast DDS 2.9.1, it is what makes KEEP_ALL writers work:
// a VOLATILE KEEP_ALL writer stalled for a second every few ticks (8 lockstep ticks/s instead
// of 1400).
template <typename Qos>
void base(Qos& q) {
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  // Loss tests need every byte to cross the transport they break (DESIGN.md).
  q.data_sharing().off();
}

template <typename Qos>
void keep_last(Qos& q, std::int32_t depth, std::int32_t instances) {
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_instances = instances;
  q.resource_limits().max_samples_per_instance = depth;
  q.resource_limits().max_samples = depth * instances;
}

// A full writer history blocks the writer until its readers acknowledge, and a full reader
// history stops acknowledging: back-pressure from a slow reader instead of lost ticks.
template <typename Qos>
void keep_all(Qos& q, std::int32_t per_instance, std::int32_t instances) {
  q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  q.resource_limits().max_instances = instances;
  q.resource_limits().max_samples_per_instance = per_instance;
  q.resource_limits().max_samples = per_instance * instances;
}

// Lockstep: a lost sample stalls the whole team until it is repaired, and the repair starts
// with the writer's next heartbeat. The next tick's write would carry one, but it waits for this
// tick's barrier, so without a periodic one (default 3 s) every loss ran into the barrier
// timeout (measured with 30 % loss on a UAV's link: 909 timeouts of 0.2 s in a 300 s fig9):
// hence kLockstepHeartbeat (qos.hpp).

void repair_quickly(dds::DataWriterQos& q) {
  q.reliable_writer_qos().times.heartbeatPeriod = Duration_t(kLockstepHeartbeat);
}

void blocking(dds::DataWriterQos& q) {
  // A full lockstep history waits for the slow reader rather than failing the write.
  q.reliability().max_blocking_time = Duration_t(5, 0);
}

void durable_single(dds::DataWriterQos& q) {
  base(q);
  keep_last(q, 1, 1);
}

// Manual by topic, on the presence topic only. A reader with a finite lease asserts the writer's
// liveliness on every sample it receives, and a manual-by-topic writer on every sample it
// writes; in Fast DDS 2.9 each assertion cancels and restarts the participant's liveliness timer,
// two wake-ups of its event thread: on the state topic that was 2 per UAV and tick in the world
// (on the barrier's path) and 2 more in each UAV. On the presence topic a UAV asserts a few
// times a lease (bus::kAssertionsPerLease), whatever the tick rate. AUTOMATIC liveliness is no
// cheaper: it is announced through each participant's builtin liveliness writer to every
// participant of the domain, 4 N (N + 2) messages per second at a quarter of a 1 s lease
// (measured at N = 32 as 46 lockstep ticks/s against 67 without them).
template <typename Qos>
void liveliness(Qos& q) {
  q.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = Duration_t(bus::kLivelinessLease);
}

}  // namespace

dds::DataWriterQos mission_writer_qos() {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  durable_single(q);
  return q;
}

dds::DataReaderQos mission_reader_qos() {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  base(q);
  keep_last(q, 1, 1);
  return q;
}

dds::DataWriterQos terrain_writer_qos() {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  durable_single(q);
  // A multi-megabyte grid goes out fragmented, paced by the writer thread, not in write().
  q.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
  return q;
}

dds::DataReaderQos terrain_reader_qos() { return mission_reader_qos(); }

dds::DataWriterQos clock_writer_qos(TimeMode mode) {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  base(q);
  if (mode == TimeMode::lockstep) {
    keep_all(q, bus::kLockstepWindow, 1);
    blocking(q);
    repair_quickly(q);
  } else {
    keep_last(q, kRealtimeClockWriterDepth, 1);
  }
  return q;
}

dds::DataReaderQos clock_reader_qos(TimeMode mode) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  base(q);
  if (mode == TimeMode::lockstep) {
    // Keep all: a full reader stops acknowledging, so a starved monitor throttles the world.
    // With keep-last it silently lost ticks (measured: 320 of 5000 under a load of 15).
    keep_all(q, kLockstepReaderWindow, 1);
  } else {
    keep_last(q, kRealtimeClockReaderDepth, 1);
  }
  return q;
}

namespace {

// Real-time states over a best-effort radio: a lost packet is not repaired (no resend, no
// acknowledgement), so it does not come late either. Best effort cannot be durable; the next
// state follows a tick later anyway.
template <typename Qos>
void best_effort_states(Qos& q, TimeMode mode, RadioDelivery delivery) {
  if (mode != TimeMode::realtime || delivery != RadioDelivery::best_effort) return;
  q.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
}

}  // namespace

dds::DataWriterQos state_writer_qos(TimeMode mode, RadioDelivery delivery) {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  // Durable, so that a world or monitor that starts later gets each UAV's latest pose.
  base(q);
  keep_last(q, mode == TimeMode::lockstep ? kLockstepStateDepth : kRealtimeStateDepth, 1);
  if (mode == TimeMode::lockstep) {
    repair_quickly(q);
    // A full history (always, after the first ticks) put a heartbeat beside every state, and
    // every heartbeat had the world acknowledge: one more message each way per UAV and tick. In
    // lockstep it bought no repair: a lost state's heartbeat is lost with it, and the UAV's next
    // state waits for the barrier that waits for this one, so the periodic heartbeat (above) is
    // what repairs it either way.
    q.reliable_writer_qos().disable_heartbeat_piggyback = true;
  }
  // No liveliness here: the presence writer beside it carries it (presence_writer_qos).
  best_effort_states(q, mode, delivery);
  return q;
}

dds::DataReaderQos state_reader_qos(TimeMode mode, const QosSizing& s, RadioDelivery delivery) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  base(q);
  keep_last(q, mode == TimeMode::lockstep ? kLockstepStateDepth : kRealtimeStateDepth, s.uavs);
  best_effort_states(q, mode, delivery);
  return q;
}

dds::DataReaderQos monitor_state_reader_qos(const QosSizing& s, RadioDelivery delivery) {
  dds::DataReaderQos q = state_reader_qos(TimeMode::realtime, s, delivery);
  // The monitor takes its samples in batches (every 20 ms or so) only to count them: room for
  // a batch at high rates, or it would count overwritten states as lost.
  keep_last(q, kLockstepStateDepth, s.uavs);
  return q;
}

// Reliable whatever the radio: the assertions are heartbeats, which Fast DDS sends to reliable
// readers only. Nothing is ever written, so the history is the smallest there is.
dds::DataWriterQos presence_writer_qos() {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  durable_single(q);
  liveliness(q);
  return q;
}

dds::DataReaderQos presence_reader_qos(const QosSizing& s) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  base(q);
  keep_last(q, 1, s.uavs);
  liveliness(q);
  return q;
}

dds::DataWriterQos belief_writer_qos() {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  durable_single(q);
  return q;
}

dds::DataReaderQos belief_reader_qos(const QosSizing& s) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  base(q);
  keep_last(q, 1, s.uavs);
  return q;
}

// One sample per tick (every target's truth in it): the same window as the clock.
dds::DataWriterQos truth_writer_qos(TimeMode mode) { return clock_writer_qos(mode); }

dds::DataReaderQos truth_reader_qos(TimeMode mode) { return clock_reader_qos(mode); }

}  // namespace uavcov::wire

// ---- per-topic profiles ----------------------------------------------------------------------

namespace uavcov::wire {

namespace {

namespace dds = eprosima::fastdds::dds;

// One element of a profile that uavcov applies, and what it sets.
template <typename Qos>
struct Element {
  const char* path;  // below the profile's element: "qos.reliability.kind"
  void (*copy)(const Qos& from, Qos& to);
};

// What data_writer and data_reader profiles have in common (Fast DDS 2.9's XML schema).
template <typename Qos>
std::vector<Element<Qos>> common_elements() {
  return {
      {"topic.historyQos.kind", [](const Qos& f, Qos& t) { t.history().kind = f.history().kind; }},
      {"topic.historyQos.depth", [](const Qos& f, Qos& t) { t.history().depth = f.history().depth; }},
      {"topic.resourceLimitsQos.max_samples",
       [](const Qos& f, Qos& t) { t.resource_limits().max_samples = f.resource_limits().max_samples; }},
      {"topic.resourceLimitsQos.max_instances",
       [](const Qos& f, Qos& t) {
         t.resource_limits().max_instances = f.resource_limits().max_instances;
       }},
      {"topic.resourceLimitsQos.max_samples_per_instance",
       [](const Qos& f, Qos& t) {
         t.resource_limits().max_samples_per_instance = f.resource_limits().max_samples_per_instance;
       }},
      {"topic.resourceLimitsQos.allocated_samples",
       [](const Qos& f, Qos& t) {
         t.resource_limits().allocated_samples = f.resource_limits().allocated_samples;
       }},
      {"topic.resourceLimitsQos.extra_samples",
       [](const Qos& f, Qos& t) {
         t.resource_limits().extra_samples = f.resource_limits().extra_samples;
       }},
      {"qos.durability.kind", [](const Qos& f, Qos& t) { t.durability().kind = f.durability().kind; }},
      {"qos.liveliness.kind", [](const Qos& f, Qos& t) { t.liveliness().kind = f.liveliness().kind; }},
      {"qos.liveliness.lease_duration",
       [](const Qos& f, Qos& t) { t.liveliness().lease_duration = f.liveliness().lease_duration; }},
      {"qos.liveliness.announcement_period",
       [](const Qos& f, Qos& t) {
         t.liveliness().announcement_period = f.liveliness().announcement_period;
       }},
      {"qos.reliability.kind",
       [](const Qos& f, Qos& t) { t.reliability().kind = f.reliability().kind; }},
      {"qos.reliability.max_blocking_time",
       [](const Qos& f, Qos& t) {
         t.reliability().max_blocking_time = f.reliability().max_blocking_time;
       }},
      {"qos.deadline.period", [](const Qos& f, Qos& t) { t.deadline().period = f.deadline().period; }},
      {"qos.lifespan.duration",
       [](const Qos& f, Qos& t) { t.lifespan().duration = f.lifespan().duration; }},
      {"qos.latencyBudget.duration",
       [](const Qos& f, Qos& t) { t.latency_budget().duration = f.latency_budget().duration; }},
      {"qos.ownership.kind", [](const Qos& f, Qos& t) { t.ownership().kind = f.ownership().kind; }},
      {"qos.data_sharing", [](const Qos& f, Qos& t) { t.data_sharing() = f.data_sharing(); }},
      {"historyMemoryPolicy",
       [](const Qos& f, Qos& t) {
         t.endpoint().history_memory_policy = f.endpoint().history_memory_policy;
       }},
  };
}

using WriterQos = dds::DataWriterQos;
using ReaderQos = dds::DataReaderQos;

const std::vector<Element<WriterQos>>& writer_elements() {
  static const std::vector<Element<WriterQos>> table = [] {
    auto t = common_elements<WriterQos>();
    t.insert(t.end(), {
        {"qos.ownershipStrength.value",
         [](const WriterQos& f, WriterQos& q) { q.ownership_strength() = f.ownership_strength(); }},
        {"qos.publishMode.kind",
         [](const WriterQos& f, WriterQos& q) { q.publish_mode().kind = f.publish_mode().kind; }},
        {"qos.disablePositiveAcks",
         [](const WriterQos& f, WriterQos& q) {
           q.reliable_writer_qos().disable_positive_acks = f.reliable_writer_qos().disable_positive_acks;
         }},
        {"times.initialHeartbeatDelay",
         [](const WriterQos& f, WriterQos& q) {
           q.reliable_writer_qos().times.initialHeartbeatDelay =
               f.reliable_writer_qos().times.initialHeartbeatDelay;
         }},
        {"times.heartbeatPeriod",
         [](const WriterQos& f, WriterQos& q) {
           q.reliable_writer_qos().times.heartbeatPeriod = f.reliable_writer_qos().times.heartbeatPeriod;
         }},
        {"times.nackResponseDelay",
         [](const WriterQos& f, WriterQos& q) {
           q.reliable_writer_qos().times.nackResponseDelay =
               f.reliable_writer_qos().times.nackResponseDelay;
         }},
        {"times.nackSupressionDuration",
         [](const WriterQos& f, WriterQos& q) {
           q.reliable_writer_qos().times.nackSupressionDuration =
               f.reliable_writer_qos().times.nackSupressionDuration;
         }},
    });
    return t;
  }();
  return table;
}

const std::vector<Element<ReaderQos>>& reader_elements() {
  static const std::vector<Element<ReaderQos>> table = [] {
    auto t = common_elements<ReaderQos>();
    t.insert(t.end(), {
        {"qos.disablePositiveAcks",
         [](const ReaderQos& f, ReaderQos& q) {
           q.reliable_reader_qos().disable_positive_ACKs = f.reliable_reader_qos().disable_positive_ACKs;
         }},
        {"times.initialAcknackDelay",
         [](const ReaderQos& f, ReaderQos& q) {
           q.reliable_reader_qos().times.initialAcknackDelay =
               f.reliable_reader_qos().times.initialAcknackDelay;
         }},
        {"times.heartbeatResponseDelay",
         [](const ReaderQos& f, ReaderQos& q) {
           q.reliable_reader_qos().times.heartbeatResponseDelay =
               f.reliable_reader_qos().times.heartbeatResponseDelay;
         }},
    });
    return t;
  }();
  return table;
}

// Whether the element at `leaf` is (inside) the one at `path`.
bool covers(const std::string& path, const std::string& leaf) {
  return leaf == path || (leaf.size() > path.size() && leaf.compare(0, path.size(), path) == 0 &&
                          leaf[path.size()] == '.');
}

// The paths of the elements without child elements below `node` (attributes and comments aside).
void collect_leaves(const boost::property_tree::ptree& node, const std::string& prefix,
                    std::set<std::string>& leaves) {
  bool has_children = false;
  for (const auto& [name, child] : node) {
    if (name == "<xmlattr>" || name == "<xmlcomment>") continue;
    has_children = true;
    collect_leaves(child, prefix.empty() ? name : prefix + "." + name, leaves);
  }
  if (!has_children && !prefix.empty()) leaves.insert(prefix);
}

template <typename Qos>
void check_elements(const std::vector<Element<Qos>>& table, const std::set<std::string>& leaves,
                    const std::string& file, const std::string& kind, const std::string& name) {
  for (const std::string& leaf : leaves) {
    const bool applied = std::any_of(table.begin(), table.end(),
                                     [&](const Element<Qos>& e) { return covers(e.path, leaf); });
    if (!applied) {
      throw std::runtime_error(file + ": the " + kind + " profile '" + name + "' sets <" + leaf +
                               ">, which uavcov does not apply to its topics (docs/interop.md "
                               "lists what it does)");
    }
  }
}

template <typename Qos>
void apply_elements(const std::vector<Element<Qos>>& table, const std::set<std::string>& leaves,
                    const Qos& profile, Qos& qos) {
  bool limits_named = false;
  for (const Element<Qos>& e : table) {
    const bool named = std::any_of(leaves.begin(), leaves.end(),
                                   [&](const std::string& leaf) { return covers(e.path, leaf); });
    if (!named) continue;
    e.copy(profile, qos);
    if (covers("topic.resourceLimitsQos.max_samples_per_instance", e.path)) limits_named = true;
  }
  // A deeper history than uavcov's limits hold would be refused by Fast DDS as inconsistent:
  // unless the profile sets the limits too, they grow with it.
  auto& limits = qos.resource_limits();
  if (!limits_named && qos.history().kind == dds::KEEP_LAST_HISTORY_QOS &&
      limits.max_samples_per_instance > 0 && limits.max_samples_per_instance < qos.history().depth) {
    limits.max_samples_per_instance = qos.history().depth;
    if (limits.max_samples > 0 && limits.max_instances > 0) {
      limits.max_samples = std::max(limits.max_samples, qos.history().depth * limits.max_instances);
    }
  }
}

bool is_topic(const std::string& name) {
  return std::any_of(topics::kAll.begin(), topics::kAll.end(),
                     [&](const char* t) { return name == t; });
}

}  // namespace

TopicProfiles TopicProfiles::load(const std::string& file) {
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::read_xml(file, tree, boost::property_tree::xml_parser::trim_whitespace);
  } catch (const boost::property_tree::xml_parser_error& e) {
    throw std::runtime_error("cannot read DDS profile file '" + file + "': " + e.message() +
                             " (line " + std::to_string(e.line()) + ")");
  }
  // Fast DDS takes <profiles> as the root or inside <dds>.
  const auto* profiles = tree.get_child_optional("dds.profiles").get_ptr();
  if (profiles == nullptr) profiles = tree.get_child_optional("profiles").get_ptr();
  TopicProfiles result;
  result.file_ = file;
  if (profiles == nullptr) return result;
  for (const auto& [kind, profile] : *profiles) {
    // <publisher> and <subscriber> are Fast DDS's older names of the same profiles.
    const bool writer = kind == "data_writer" || kind == "publisher";
    const bool reader = kind == "data_reader" || kind == "subscriber";
    if (!writer && !reader) continue;
    const std::string name = profile.get<std::string>("<xmlattr>.profile_name", "");
    if (!is_topic(name)) {
      if (name.rfind("uavcov/", 0) == 0 || name.rfind(std::string(kRos2TopicPrefix) + "uavcov/", 0) == 0) {
        throw std::runtime_error(file + ": the " + kind + " profile '" + name +
                                 "' is named after no uavcov topic (profiles take the topic names "
                                 "uavcov/mission, uavcov/terrain, uavcov/clock, uavcov/uav_state, "
                                 "uavcov/uav_presence, uavcov/team_belief, uavcov/target_truth, "
                                 "with --ros2-names too)");
      }
      continue;  // another application's profile
    }
    std::set<std::string> leaves;
    collect_leaves(profile, "", leaves);
    if (writer) {
      check_elements(writer_elements(), leaves, file, kind, name);
      result.writers_[name] = std::move(leaves);
    } else {
      check_elements(reader_elements(), leaves, file, kind, name);
      result.readers_[name] = std::move(leaves);
    }
  }
  return result;
}

void TopicProfiles::apply(const std::string& topic, dds::Publisher& publisher,
                          dds::DataWriterQos& qos) const {
  const auto it = writers_.find(topic);
  if (it == writers_.end()) return;
  dds::DataWriterQos profile;
  if (publisher.get_datawriter_qos_from_profile(topic, profile) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(file_ + ": Fast DDS did not load the data_writer profile '" + topic +
                             "'");
  }
  apply_elements(writer_elements(), it->second, profile, qos);
}

void TopicProfiles::apply(const std::string& topic, dds::Subscriber& subscriber,
                          dds::DataReaderQos& qos) const {
  const auto it = readers_.find(topic);
  if (it == readers_.end()) return;
  dds::DataReaderQos profile;
  if (subscriber.get_datareader_qos_from_profile(topic, profile) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(file_ + ": Fast DDS did not load the data_reader profile '" + topic +
                             "'");
  }
  apply_elements(reader_elements(), it->second, profile, qos);
}

}  // namespace uavcov::wire
