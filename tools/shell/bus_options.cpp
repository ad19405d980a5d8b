#include "bus_options.hpp"

#include <stdexcept>

namespace po = boost::program_options;

namespace uavcov::wire {

void add_bus_options(po::options_description& options, BusCommandLine& cli, bool launcher) {
  auto* server = po::value(&cli.discovery_server);
  if (launcher) server->implicit_value(kStartDiscoveryServer);
  options.add_options()
      ("domain", po::value(&cli.domain)->default_value(kDefaultDomain),
       "DDS domain id (0-232); not ROS 2's 0 by default (docs/interop.md)")
      ("transport", po::value(&cli.transport),
       "local: shared memory + UDP on loopback (default, one host); "
       "udp: UDP on every interface, no shared memory (several hosts or containers)")
      ("dds-profile", po::value(&cli.profile_file),
       "Fast DDS XML profile file: its default participant profile, and data_writer and "
       "data_reader profiles named after a topic (uavcov/uav_state) on top of uavcov's QoS of "
       "that topic (docs/interop.md)")
      ("discovery-server", server,
       launcher ? "HOST:PORT of a 'fastdds discovery' server, for networks without multicast; "
                  "without a value, start one on 127.0.0.1:11811 for this run"
                : "HOST:PORT of a 'fastdds discovery' server, for networks without multicast")
      ("security", po::value(&cli.security_dir),
       "folder made by 'uavcov certs': authenticate, encrypt and check permissions")
      ("ros2-names", po::bool_switch(&cli.ros2_names),
       "name topics and types as ROS 2 does (rt/uavcov/..., uavcov_msgs::msg::dds_::X_), so "
       "that ROS 2 tools with the uavcov_msgs package see them (docs/interop.md); every "
       "process of a team must agree");
  // Each node process's own (not passed on by the launcher, which would give all children one).
  if (!launcher) {
    const auto at_least_zero = [](int id) {
      if (id < 0) {
        throw po::validation_error(po::validation_error::invalid_option_value, "participant-id",
                                   std::to_string(id));
      }
    };
    options.add_options()("participant-id", po::value(&cli.participant_id)->notifier(at_least_zero),
                          "where this process's participant id (and so its unicast ports) starts: "
                          "by default its role's (world 0, monitor 1, uav<N> N + 1)");
  }
}

BusOptions to_bus_options(const BusCommandLine& cli, const std::string& identity,
                          const std::string& name) {
  BusOptions o;
  if (cli.domain < 0 || cli.domain > 232) {
    throw std::invalid_argument("--domain must be in 0-232, got " + std::to_string(cli.domain));
  }
  o.domain = cli.domain;
  if (cli.transport == "local") {
    o.transport = Transport::local;
  } else if (cli.transport == "udp") {
    o.transport = Transport::udp;
  } else if (!cli.transport.empty()) {
    throw std::invalid_argument("--transport must be local or udp, got '" + cli.transport + "'");
  }
  o.profile_file = cli.profile_file;
  if (!cli.discovery_server.empty()) parse_host_port(cli.discovery_server);  // fail early
  o.discovery_server = cli.discovery_server;
  o.security_dir = cli.security_dir;
  o.naming = cli.ros2_names ? Naming::ros2 : Naming::uavcov;
  o.identity = identity;
  o.participant_id = participant_id_of(identity);
  if (cli.participant_id >= 0) {
    // Fast DDS exits when a port it computes exceeds 65535: refuse such an id here instead.
    const std::uint32_t user_port =
        unicast_ports({}, static_cast<std::uint32_t>(cli.domain), cli.participant_id).second;
    if (user_port > kLastPort) {
      throw std::invalid_argument("--participant-id " + std::to_string(cli.participant_id) +
                                  " gives port " + std::to_string(user_port) + " on domain " +
                                  std::to_string(cli.domain) + ", above 65535");
    }
    o.participant_id = cli.participant_id;
  }
  o.name = name;
  return o;
}

std::vector<std::string> bus_arguments(const BusCommandLine& cli) {
  std::vector<std::string> args = {"--domain", std::to_string(cli.domain)};
  if (!cli.transport.empty()) args.insert(args.end(), {"--transport", cli.transport});
  if (!cli.profile_file.empty()) args.insert(args.end(), {"--dds-profile", cli.profile_file});
  if (!cli.discovery_server.empty()) {
    args.insert(args.end(), {"--discovery-server", cli.discovery_server});
  }
  if (!cli.security_dir.empty()) args.insert(args.end(), {"--security", cli.security_dir});
  if (cli.ros2_names) args.emplace_back("--ros2-names");
  return args;
}

}  // namespace uavcov::wire
