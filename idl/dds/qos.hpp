#pragma once
// The QoS of every topic (DESIGN.md "Topics"), in one place. Lockstep writers keep all samples
// in bounded histories, so that a slow reader (the monitor) throttles the world instead of
// losing ticks; real-time topics keep the last few (late data is just late).
#include "bus.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace uavcov::wire {

struct QosSizing {
  std::int32_t uavs = 64;     // instances of the keyed UAV topics
  std::int32_t targets = 64;  // instances of the keyed target topic
};

eprosima::fastdds::dds::DataWriterQos mission_writer_qos();
eprosima::fastdds::dds::DataReaderQos mission_reader_qos();
eprosima::fastdds::dds::DataWriterQos terrain_writer_qos();
eprosima::fastdds::dds::DataReaderQos terrain_reader_qos();
eprosima::fastdds::dds::DataWriterQos clock_writer_qos(TimeMode mode);
eprosima::fastdds::dds::DataReaderQos clock_reader_qos(TimeMode mode);
// `delivery`: real time only (lockstep states are always reliable: the barrier waits for them).
eprosima::fastdds::dds::DataWriterQos state_writer_qos(TimeMode mode, RadioDelivery delivery);
eprosima::fastdds::dds::DataReaderQos state_reader_qos(TimeMode mode, const QosSizing& s,
                                                       RadioDelivery delivery);
// Real time only: the monitor counts every state the UAVs publish.
eprosima::fastdds::dds::DataReaderQos monitor_state_reader_qos(const QosSizing& s,
                                                               RadioDelivery delivery);
eprosima::fastdds::dds::DataWriterQos belief_writer_qos();
eprosima::fastdds::dds::DataReaderQos belief_reader_qos(const QosSizing& s);
eprosima::fastdds::dds::DataWriterQos truth_writer_qos(TimeMode mode);
eprosima::fastdds::dds::DataReaderQos truth_reader_qos(TimeMode mode);

// (bus::kLockstepWindow, bus.hpp: ticks the world may run ahead of the slowest lockstep reader.)
// A lockstep clock or truth reader keeps all, up to this many samples: a full reader stops
// acknowledging, so a starved monitor throttles the world.
inline constexpr std::int32_t kLockstepReaderWindow = 4 * bus::kLockstepWindow;
// Real time: the clock and truth samples a starved reader may still fetch before they are
// overwritten (writer), and over a second of ticks for a starved monitor (reader).
inline constexpr std::int32_t kRealtimeClockWriterDepth = 64;
inline constexpr std::int32_t kRealtimeClockReaderDepth = 256;
// UAV state history: in lockstep more than the ticks a reader can fall behind (the truth
// topic's window bounds that), so no state is overwritten before it is read; in real time the
// latest two.
inline constexpr std::int32_t kLockstepStateDepth = 2 * bus::kLockstepWindow;
inline constexpr std::int32_t kRealtimeStateDepth = 2;
// Heartbeat period of the per-tick lockstep writers (clock, truth, UAV state), s.
inline constexpr double kLockstepHeartbeat = 0.05;

// The participant's lease, and how often it is announced, s (idl/dds/participant.cpp): a dead
// process's endpoints are removed within seconds instead of Fast DDS's default 20 s.
inline constexpr double kParticipantLease = 8.0;
inline constexpr double kParticipantLeaseAnnouncement = 2.0;

}  // namespace uavcov::wire
