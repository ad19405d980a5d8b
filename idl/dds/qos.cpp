#include "qos.hpp"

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

// Manual by topic: every state written asserts the writer's liveliness, and the UAV asserts it
// itself only while it has nothing to write (UavNode). AUTOMATIC liveliness sends its own
// announcements through the participant's liveliness writer to every participant of the domain:
// at a quarter of a 1 s lease that is 4 N (N + 2) messages per second, measured at N = 32 as
// 46 lockstep ticks/s against 67 without them.
void liveliness(dds::DataWriterQos& q) {
  q.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = Duration_t(bus::kLivelinessLease);
}

void liveliness(dds::DataReaderQos& q) {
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
  if (mode == TimeMode::lockstep) repair_quickly(q);
  liveliness(q);
  best_effort_states(q, mode, delivery);
  return q;
}

dds::DataReaderQos state_reader_qos(TimeMode mode, const QosSizing& s, RadioDelivery delivery) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  base(q);
  keep_last(q, mode == TimeMode::lockstep ? kLockstepStateDepth : kRealtimeStateDepth, s.uavs);
  liveliness(q);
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
