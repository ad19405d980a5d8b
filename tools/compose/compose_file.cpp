#include "compose_file.hpp"

#include <cctype>
#include <sstream>

namespace uavcov::tools {

namespace {

// A YAML double-quoted scalar. `literal` text also has its '$' doubled, so that compose does not
// take it for a variable; the file's own ${VAR:-default} are written unescaped.
std::string quoted(const std::string& text, bool literal = true) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '$' && literal) out += '$';
    out += c;
  }
  return out + "\"";
}

std::string flow_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

std::vector<std::string> quoted_all(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) out.push_back(quoted(item));
  return out;
}

// What every node's command line ends with: its status file and the bus through the server.
std::vector<std::string> node_arguments() {
  return quoted_all({"--status-file", kStatusFile, "--transport", "udp", "--discovery-server",
                     "discovery:" + std::to_string(kDiscoveryPort)});
}

std::string command_line(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return "    command: " + flow_list(head) + "\n";
}

}  // namespace

std::string compose_name(const std::string& text) {
  std::string name;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    name += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : (c == '_' ? '_' : '-');
  }
  return name;
}

std::string compose_file(const ComposeSpec& spec) {
  std::string ids;
  for (const int id : spec.uav_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  std::ostringstream out;
  out << "# The uavcov swarm of mission " << spec.mission << " (UAVs " << ids
      << "), one container per process,\n"
         "# written by `"
      << spec.made_by << "`. Start it with (docker/README.md)\n"
         "#   docker compose -f FILE up --exit-code-from monitor\n"
         "#   docker/swarm.py -f FILE                                  (podman)\n"
         "# The containers are on an internal network (no route off it) and talk UDP, discovery\n"
         "# through the Fast DDS discovery server. The swarm ends with the monitor. Variables:\n"
         "# IMAGE (default uavcov), MODE (realtime or lockstep), RATE (simulated seconds per\n"
         "# second in real time, default 5), RUNS (the host's report folder, default ./runs).\n"
      << "name: " << spec.project << "\n"
      << R"(
x-node: &node
  image: ${IMAGE:-uavcov}
  networks: [swarm]
  depends_on:
    discovery: {condition: service_healthy}
  # Healthy once the process has joined the mission: its status file says briefed, flying or
  # holding (waiting before the mission, finishing, finished or failed after it).
  healthcheck:
    test: ["CMD", "grep", "-qxE", "briefed|flying|holding", ")"
      << kStatusFile << R"("]
    interval: 1s
    timeout: 1s
    retries: 3
    start_period: 120s

services:
  discovery:
    image: ${IMAGE:-uavcov}
    networks: [swarm]
)" << command_line(quoted_all({"fastdds", "discovery", "-i", "0", "-l", "0.0.0.0", "-p",
                                std::to_string(kDiscoveryPort)}),
                    {})
      << R"(    # It ends on SIGINT (Ctrl-C); SIGTERM it ignores, as a container's first process.
    stop_signal: SIGINT
    # Healthy once it listens on UDP 11811 (hexadecimal 2E23 in /proc/net/udp).
    healthcheck:
      test: ["CMD", "grep", "-q", ":2E23 ", "/proc/net/udp"]
      interval: 1s
      timeout: 1s
      retries: 30

  monitor:
    <<: *node
    volumes: ["${RUNS:-./runs}:/runs"]
)" << command_line(quoted_all({"uavcov-monitor", "--out", "/runs/" + compose_name(spec.mission)}), node_arguments());
  for (const int id : spec.uav_ids) {
    out << "\n  uav" << id << ":\n    <<: *node\n"
        << command_line(quoted_all({"uavcov-uav", "--id", std::to_string(id)}), node_arguments());
  }
  out << "\n  # Last: in real time it flies as soon as the roster's UAVs are there.\n"
         "  world:\n    <<: *node\n    depends_on:\n"
         "      discovery: {condition: service_healthy}\n"
         "      monitor: {condition: service_started}\n";
  for (const int id : spec.uav_ids) out << "      uav" << id << ": {condition: service_started}\n";
  if (spec.scenario_mount) {
    out << "    volumes: [" << quoted(*spec.scenario_mount + ":" + kScenarioMount + ":ro") << "]\n";
  }
  std::vector<std::string> world = {quoted("uavcov-world")};
  if (!spec.scenario.empty()) world.push_back(quoted(spec.scenario));
  world.push_back(quoted("--mode"));
  world.push_back(quoted("${MODE:-realtime}", false));
  world.push_back(quoted("--rate"));
  world.push_back(quoted("${RATE:-5}", false));
  for (const std::string& a : spec.world_arguments) world.push_back(quoted(a));
  out << command_line(world, node_arguments())
      << "\nnetworks:\n  swarm:\n    internal: true\n";
  return out.str();
}

}  // namespace uavcov::tools
