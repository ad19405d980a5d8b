#pragma once
// The compose file of a uavcov swarm: one container per process (a Fast DDS discovery server,
// the monitor, one per UAV id of the roster, the world) on an internal network, UDP between
// them, healthchecks on the nodes' --status-file and start-up order by depends_on conditions.
// The same file serves `docker compose up --exit-code-from monitor` and docker/swarm.py (podman).
#include <optional>
#include <string>
#include <vector>

namespace uavcov::tools {

struct ComposeSpec {
  std::string project;       // compose project name (lowercase letters, digits, '-', '_')
  std::string made_by;       // the command that wrote the file, for its header comment
  std::string mission;       // the scenario's name: the header, the report folder /runs/<name>
  std::string scenario;      // the scenario file as the world's container sees it; empty: the
                             // world's embedded default mission
  std::optional<std::string> scenario_mount;  // host folder mounted read-only at kScenarioMount
  std::vector<int> uav_ids;  // one service uav<id> each
  std::vector<std::string> world_arguments;  // after the scenario: --seed, --set ...
};

// Where a scenario that is not one of the image's shipped ones is mounted in the world's container.
inline constexpr const char* kScenarioMount = "/scenario";
// The image's shipped scenarios (the Debian package installs to /usr).
inline constexpr const char* kImageScenarios = "/usr/share/uavcov/scenarios";
// Each node's --status-file inside its container, read by its healthcheck.
inline constexpr const char* kStatusFile = "/tmp/uavcov.status";
// The discovery server's UDP port.
inline constexpr int kDiscoveryPort = 11811;

// The compose file's text. @pre spec.uav_ids is not empty.
std::string compose_file(const ComposeSpec& spec);

// A name compose accepts (projects, folders) from a scenario's: lowercase letters, digits and
// '_' kept, every other character '-'.
std::string compose_name(const std::string& text);

}  // namespace uavcov::tools
