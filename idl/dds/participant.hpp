#pragma once
// A process's connection to the bus: one DomainParticipant with the project's transport choice,
// its publisher and subscriber, and the topics of the wire contract. Owns every entity it
// creates and deletes them in its destructor (the Fast DDS example skeleton).
#include "topics.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/PortParameters.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace uavcov::wire {

enum class Transport {
  local,  // one host: shared memory plus UDPv4 on loopback only (the default)
  udp,    // several hosts or containers: UDPv4 on every interface, no shared memory
};

struct BusOptions {
  int domain = kDefaultDomain;
  Naming naming = Naming::uavcov;  // topic and type names on the wire (topics.hpp)
  // Unset with a profile file: the profile's transports apply. Unset otherwise: local.
  std::optional<Transport> transport;
  std::string profile_file;      // Fast DDS XML profiles; the default participant profile applies
  std::string discovery_server;  // HOST:PORT of a `fastdds discovery` server: be its client
  std::string security_dir;      // certificates made by `uavcov certs` (DDS Security)
  std::string identity;          // security identity in security_dir: world, monitor, uav<N>
  std::string name;              // participant name, shown by discovery tools
  // Shared-memory segment of this participant (transport local). The world's must hold the
  // terrain grid; others send small samples, and every segment counts against /dev/shm.
  std::uint32_t shm_segment_bytes = 4u << 20;
  // Where Fast DDS starts looking for this participant's unicast ports (-1: at 0). Each
  // participant of a host needs its own; Fast DDS tries the next pair when a pair is taken, at
  // most 100 times, so that with everyone starting at 0 the 101st participant of a host got none
  // and could neither be reached nor discovered (a 112-UAV team never started).
  std::int32_t participant_id = -1;
};

// The participant id a process of `identity` starts from (BusOptions::participant_id): world 0,
// monitor 1, uav<N> N + 1, so that a team's processes start on ports of their own; -1 (Fast DDS
// chooses) for any other identity and for UAV ids beyond kHintedUavs.
inline constexpr int kHintedUavs = 500;
std::int32_t participant_id_of(const std::string& identity);

// The metatraffic and user unicast ports of participant `id` by the RTPS port formula (Fast DDS
// exits when one it computes exceeds kLastPort).
inline constexpr std::uint32_t kLastPort = 65535;
inline std::pair<std::uint32_t, std::uint32_t> unicast_ports(
    const eprosima::fastrtps::rtps::PortParameters& port, std::uint32_t domain, std::int32_t id) {
  const std::uint32_t base = std::uint32_t{port.portBase} + port.domainIDGain * domain +
                             port.participantIDGain * static_cast<std::uint32_t>(id);
  return {base + port.offsetd1, base + port.offsetd3};
}

// The first participant id from `hint` on (at most 100 on, as Fast DDS itself tries) whose
// two unicast ports, by the RTPS port formula with `port`, have no shared-memory port segment
// (`fastrtps_port<P>`) in `shm_dir`. A segment there belongs to a live participant or was left by
// a killed one; reopening a left one makes Fast DDS 2.9 delete and recreate it while the
// participants that wrote to the killed process keep writing into the deleted copy, so a
// restarted process on the same ports could go unheard over shared memory (eProsima/Fast-DDS
// pull request 4728, after 2.9). A UDP-only participant has no segments: it keeps `hint`.
std::int32_t participant_id_clear_of_segments(std::int32_t hint, std::uint32_t domain,
                                              const eprosima::fastrtps::rtps::PortParameters& port,
                                              const std::string& shm_dir = "/dev/shm");

// Parses "HOST:PORT" (HOST an IPv4 address or a name). @throws std::invalid_argument
std::pair<std::string, std::uint16_t> parse_host_port(const std::string& text);

class Participant {
 public:
  // @throws std::runtime_error when the participant cannot be created (bad profile file,
  // unreadable certificates, ...), with what went wrong.
  explicit Participant(const BusOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }

  // The topic `name` (one of topics.hpp's) with the type of `PubSubType`, created on first use,
  // under the names of the options' naming (topics.hpp).
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const char* name) {
    return topic_with(name, []() -> eprosima::fastdds::dds::TopicDataType* { return new PubSubType(); });
  }

  // @throws std::runtime_error naming the topic when Fast DDS refuses the entity (for example a
  // security permission that does not allow it).
  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::Topic* topic,
                                             const eprosima::fastdds::dds::DataWriterQos& qos,
                                             eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader* reader(eprosima::fastdds::dds::Topic* topic,
                                             const eprosima::fastdds::dds::DataReaderQos& qos,
                                             eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

 private:
  eprosima::fastdds::dds::Topic* topic_with(const char* name,
                                            eprosima::fastdds::dds::TopicDataType* (*make)());

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  Naming naming_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::TypeSupport> types_;
};

}  // namespace uavcov::wire
