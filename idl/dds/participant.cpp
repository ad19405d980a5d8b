#include "participant.hpp"

#include "qos.hpp"
#include "security.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <netdb.h>

#include <arpa/inet.h>

#include <charconv>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace uavcov::wire {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;

namespace {

// A message may take a quarter of its segment: the terrain grid of a 1000 x 1000 DEM (4 MB)
// needs the world's 32 MB segment (the default 512 kB one refuses it).
constexpr std::uint32_t kShmMessagesPerSegment = 4;
constexpr std::uint32_t kSocketBufferBytes = 4u << 20;

void set_transports(dds::DomainParticipantQos& q, Transport transport, std::uint32_t segment_bytes) {
  q.transport().use_builtin_transports = false;
  q.transport().user_transports.clear();
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  if (transport == Transport::local) {
    auto shm = std::make_shared<SharedMemTransportDescriptor>();
    shm->segment_size(segment_bytes);
    shm->max_message_size(segment_bytes / kShmMessagesPerSegment);
    q.transport().user_transports.push_back(shm);
    // Loopback only: discovery multicast can never leave the machine.
    udp->interfaceWhiteList.push_back("127.0.0.1");
  }
  udp->sendBufferSize = kSocketBufferBytes;
  udp->receiveBufferSize = kSocketBufferBytes;
  q.transport().user_transports.push_back(udp);
  // The participant-level sizes are the ones the UDP sockets actually get.
  q.transport().send_socket_buffer_size = kSocketBufferBytes;
  q.transport().listen_socket_buffer_size = kSocketBufferBytes;
}

// A dead process's endpoints are removed within seconds instead of the default 20 s lease
// (DESIGN.md: "the participant lease then cleans it up: shorten it"). Not shorter: a vehicle's
// death is noticed by its state writer's 1 s liveliness anyway, and a 3 s lease, measured with
// 66 participants starting on 2 cores, expired under start-up load and tripped an assertion in
// Fast DDS 2.9.1 (PDP::check_remote_participant_liveliness).
void set_short_lease(dds::DomainParticipantQos& q) {
  auto& d = q.wire_protocol().builtin.discovery_config;
  d.leaseDuration = eprosima::fastrtps::Duration_t(kParticipantLease);
  d.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(kParticipantLeaseAnnouncement);
}

std::string resolve_ipv4(const std::string& host) {
  in_addr address{};
  if (inet_pton(AF_INET, host.c_str(), &address) == 1) return host;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  addrinfo* result = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &result) != 0 || result == nullptr) {
    throw std::runtime_error("cannot resolve discovery server host '" + host + "'");
  }
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(result->ai_addr)->sin_addr, text, sizeof text);
  freeaddrinfo(result);
  return text;
}

// Client of a `fastdds discovery -i 0` server: its GUID prefix is the well-known one of id 0.
void set_discovery_client(dds::DomainParticipantQos& q, const std::string& host_port) {
  const auto [host, port] = parse_host_port(host_port);
  rtps::RemoteServerAttributes server;
  server.ReadguidPrefix("44.53.00.5f.45.50.52.4f.53.49.4d.41");
  rtps::Locator_t locator;
  rtps::IPLocator::setIPv4(locator, resolve_ipv4(host));
  locator.port = port;
  server.metatrafficUnicastLocatorList.push_back(locator);
  auto& d = q.wire_protocol().builtin.discovery_config;
  d.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  // How often a client pings the server until the server has it (default 450 ms): 64 UAVs,
  // 640 targets through a server went from 12.5 s to 9.6 s from launch to the first tick.
  d.discoveryServer_client_syncperiod = eprosima::fastrtps::Duration_t(0, 100'000'000);
  d.m_DiscoveryServers.push_back(server);
}

std::mutex& factory_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::pair<std::string, std::uint16_t> parse_host_port(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw std::invalid_argument("expected HOST:PORT, got '" + text + "'");
  }
  unsigned port = 0;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, port);
  if (ec != std::errc() || ptr != last || port == 0 || port > 65535) {
    throw std::invalid_argument("expected a port in 1-65535 in '" + text + "'");
  }
  return {text.substr(0, colon), static_cast<std::uint16_t>(port)};
}

std::int32_t participant_id_of(const std::string& identity) {
  if (identity == "world") return 0;
  if (identity == "monitor") return 1;
  if (identity.rfind("uav", 0) != 0 || identity.size() == 3) return -1;
  int id = 0;
  const char* first = identity.data() + 3;
  const char* last = identity.data() + identity.size();
  const auto [ptr, ec] = std::from_chars(first, last, id);
  if (ec != std::errc() || ptr != last || id < 1 || id > kHintedUavs) return -1;
  return id + 1;
}

std::int32_t participant_id_clear_of_segments(std::int32_t hint, std::uint32_t domain,
                                              const eprosima::fastrtps::rtps::PortParameters& port,
                                              const std::string& shm_dir) {
  const auto has_segment = [&](std::uint32_t port_number) {
    std::error_code ignored;
    return std::filesystem::exists(shm_dir + "/fastrtps_port" + std::to_string(port_number),
                                   ignored);
  };
  constexpr std::int32_t kTries = 100;
  for (std::int32_t id = hint; id < hint + kTries; ++id) {
    const auto [metatraffic, user] = unicast_ports(port, domain, id);
    if (metatraffic > kLastPort || user > kLastPort) break;  // no such port
    if (!has_segment(metatraffic) && !has_segment(user)) return id;
  }
  return hint;  // every one taken: let Fast DDS look further
}

Participant::Participant(const BusOptions& options) : naming_(options.naming) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  std::lock_guard<std::mutex> lock(factory_mutex());
  if (!options.profile_file.empty()) {
    if (!std::filesystem::is_regular_file(options.profile_file)) {
      throw std::runtime_error("DDS profile file '" + options.profile_file + "' does not exist");
    }
    if (factory->load_XML_profiles_file(options.profile_file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load DDS profile file '" + options.profile_file +
                               "' (see the Fast DDS XML profiles documentation)");
    }
  }
  // From the factory's default, which is the XML default profile when one was loaded: a
  // participant built from anything else would silently ignore the profile.
  dds::DomainParticipantQos q = factory->get_default_participant_qos();
  if (!options.name.empty()) q.name(options.name);
  const bool explicit_transport = options.transport.has_value();
  if (options.profile_file.empty() || explicit_transport) {
    set_transports(q, options.transport.value_or(Transport::local), options.shm_segment_bytes);
  }
  if (options.profile_file.empty()) set_short_lease(q);
  if (options.participant_id >= 0) {
    q.wire_protocol().participant_id = participant_id_clear_of_segments(
        options.participant_id, static_cast<std::uint32_t>(options.domain),
        q.wire_protocol().port);
  }
  if (!options.discovery_server.empty()) set_discovery_client(q, options.discovery_server);
  if (!options.security_dir.empty()) {
    for (auto& [name, value] : security_properties(options.security_dir, options.identity)) {
      q.properties().properties().emplace_back(name, value);
    }
  }
  participant_ = factory->create_participant(options.domain, q);
  if (participant_ == nullptr && !options.security_dir.empty()) {
    // The files exist (checked above), so Fast DDS refused their content; its log says why.
    throw std::runtime_error("DDS Security refused the identity '" + options.identity + "' in '" +
                             options.security_dir +
                             "': a certificate, key, governance or permissions file is invalid, "
                             "expired or not signed by its ca.pem (see the SECURITY lines above; "
                             "remake them with 'uavcov certs DIR --force')");
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create the DDS participant on domain " +
                             std::to_string(options.domain));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("cannot create the DDS publisher or subscriber");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  std::lock_guard<std::mutex> lock(factory_mutex());
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::topic_with(const char* name, dds::TopicDataType* (*make)()) {
  const auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  dds::TypeSupport type(make());
  // Registered under the naming's type name: that is the name the topic announces and a
  // foreign reader or writer must use.
  const std::string type_name = dds_type_name(type.get_type_name(), naming_);
  if (types_.find(type_name) == types_.end()) {
    type.register_type(participant_, type_name);
    types_.emplace(type_name, type);
  }
  const std::string topic_name = dds_topic_name(name, naming_);
  dds::Topic* topic = participant_->create_topic(topic_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create topic " + topic_name);
  topics_.emplace(name, topic);
  return topic;
}

dds::DataWriter* Participant::writer(dds::Topic* topic, const dds::DataWriterQos& qos,
                             dds::DataWriterListener* listener) {
  dds::DataWriter* w = publisher_->create_datawriter(topic, qos, listener);
  if (w == nullptr) {
    throw std::runtime_error("cannot create a writer on " + topic->get_name() +
                             " (with --security: does this identity's permission allow it? with "
                             "--dds-profile: is the topic's profile consistent?)");
  }
  return w;
}

dds::DataReader* Participant::reader(dds::Topic* topic, const dds::DataReaderQos& qos,
                             dds::DataReaderListener* listener) {
  dds::DataReader* r = subscriber_->create_datareader(topic, qos, listener);
  if (r == nullptr) {
    throw std::runtime_error("cannot create a reader on " + topic->get_name() +
                             " (with --security: does this identity's permission allow it? with "
                             "--dds-profile: is the topic's profile consistent?)");
  }
  return r;
}

}  // namespace uavcov::wire
