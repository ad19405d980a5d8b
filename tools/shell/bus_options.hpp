#pragma once
// The bus options every executable takes (--domain, --transport, --dds-profile,
// --discovery-server, --security, --ros2-names), parsed by Boost.Program_options into
// BusOptions.
#include "participant.hpp"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace uavcov::wire {

struct BusCommandLine {
  int domain = kDefaultDomain;
  std::string transport;  // empty: the default (local, or the profile's)
  std::string profile_file;
  std::string discovery_server;
  std::string security_dir;
  bool ros2_names = false;
  int participant_id = -1;  // --participant-id; -1: the role's (participant_id_of)
};

// The launcher's own command line (`launcher`) also accepts --discovery-server without a value:
// it then starts a server itself, and the option reads kStartDiscoveryServer.
inline constexpr const char* kStartDiscoveryServer = "start";

void add_bus_options(boost::program_options::options_description& options, BusCommandLine& cli,
                     bool launcher = false);

// @throws std::invalid_argument with a message fit for the user.
BusOptions to_bus_options(const BusCommandLine& cli, const std::string& identity,
                          const std::string& name);

// The same options, as arguments for a child process (the launcher passes them on).
std::vector<std::string> bus_arguments(const BusCommandLine& cli);

}  // namespace uavcov::wire
