#pragma once
// The QoS of every topic (DESIGN.md "Topics"), in one place. Lockstep writers keep all samples
// in bounded histories, so that a slow reader (the monitor) throttles the world instead of
// losing ticks; real-time topics keep the last few (late data is just late).
#include "bus.hpp"

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <map>
#include <set>
#include <string>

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
// A UAV's presence (topics::kUavPresence): the liveliness of its state writer, which is watched
// here instead of on the state topic (qos.cpp says why).
eprosima::fastdds::dds::DataWriterQos presence_writer_qos();
eprosima::fastdds::dds::DataReaderQos presence_reader_qos(const QosSizing& s);
eprosima::fastdds::dds::DataWriterQos belief_writer_qos();
eprosima::fastdds::dds::DataReaderQos belief_reader_qos(const QosSizing& s);
eprosima::fastdds::dds::DataWriterQos truth_writer_qos(TimeMode mode);
eprosima::fastdds::dds::DataReaderQos truth_reader_qos(TimeMode mode);

// The per-topic QoS of a --dds-profile file: data_writer and data_reader profiles named after a
// topic of topics.hpp ("uavcov/uav_state", whatever the naming) change that topic's writers or
// readers, on top of the QoS above. A profile replaces exactly what it names, element by element
// (<historyQos><depth>, <reliability><kind>, ...); everything else stays as this file chooses it.
// Fast DDS parses the values (the file must be loaded into its factory, as Participant does);
// which elements a profile names is read from the file here, since Fast DDS's parse cannot tell
// an element set to its default from one left out.
class TopicProfiles {
 public:
  TopicProfiles() = default;  // no file: nothing changes
  // @throws std::runtime_error naming the file, the profile and the element, for an unreadable
  // file, an element uavcov does not apply (locators, ids, ...) or a profile named after no
  // topic ("uavcov/..." that topics.hpp does not have).
  static TopicProfiles load(const std::string& file);

  // Applies the profile of `topic` (a topics.hpp name), if any, to `qos`.
  void apply(const std::string& topic, eprosima::fastdds::dds::Publisher& publisher,
             eprosima::fastdds::dds::DataWriterQos& qos) const;
  void apply(const std::string& topic, eprosima::fastdds::dds::Subscriber& subscriber,
             eprosima::fastdds::dds::DataReaderQos& qos) const;

 private:
  std::string file_;
  // Per topic, the elements its profile names, as paths below the profile ("qos.reliability.kind").
  std::map<std::string, std::set<std::string>> writers_;
  std::map<std::string, std::set<std::string>> readers_;
};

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
