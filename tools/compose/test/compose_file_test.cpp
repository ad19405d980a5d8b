#include "compose_file.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace uavcov::tools {
namespace {

ComposeSpec team_of(std::vector<int> ids) {
  ComposeSpec spec;
  spec.project = "uavcov-team";
  spec.made_by = "uavcov compose team.yaml";
  spec.mission = "Team 4";
  spec.scenario = "/usr/share/uavcov/scenarios/team4.yaml";
  spec.uav_ids = std::move(ids);
  return spec;
}

std::vector<std::string> strings(const YAML::Node& list) {
  std::vector<std::string> out;
  for (const YAML::Node& item : list) out.push_back(item.as<std::string>());
  return out;
}

bool has_pair(const std::vector<std::string>& args, const std::string& key, const std::string& value) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == key && args[i + 1] == value) return true;
  }
  return false;
}

// yaml-cpp keeps the merge key `<<` as a plain key: a service's own entry, else the anchor's.
YAML::Node entry(const YAML::Node& service, const std::string& key) {
  if (service[key]) return service[key];
  return service["<<"][key];
}

TEST(ComposeFile, OneServicePerRosterUavBesideDiscoveryMonitorAndWorld) {
  // GIVEN a roster of 1, 2, 5 and 7
  const YAML::Node file = YAML::Load(compose_file(team_of({1, 2, 5, 7})));
  // THEN the services are the server, the monitor, the world and uav<id> for each id
  std::set<std::string> names;
  for (const auto& service : file["services"]) names.insert(service.first.as<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"discovery", "monitor", "world", "uav1", "uav2", "uav5", "uav7"}));
  // AND each UAV flies its own id, over UDP through the server, keeping a status file
  for (const int id : {1, 2, 5, 7}) {
    const std::vector<std::string> cmd = strings(file["services"]["uav" + std::to_string(id)]["command"]);
    ASSERT_FALSE(cmd.empty());
    EXPECT_EQ(cmd[0], "uavcov-uav");
    EXPECT_TRUE(has_pair(cmd, "--id", std::to_string(id)));
    EXPECT_TRUE(has_pair(cmd, "--transport", "udp"));
    EXPECT_TRUE(has_pair(cmd, "--discovery-server", "discovery:11811"));
    EXPECT_TRUE(has_pair(cmd, "--status-file", kStatusFile));
  }
  EXPECT_EQ(file["name"].as<std::string>(), "uavcov-team");
}

TEST(ComposeFile, WorldStartsLastAndEveryNodeWaitsForAHealthyServer) {
  const YAML::Node services = YAML::Load(compose_file(team_of({3, 4})))["services"];
  const YAML::Node world = services["world"]["depends_on"];
  EXPECT_EQ(world["discovery"]["condition"].as<std::string>(), "service_healthy");
  for (const char* started : {"monitor", "uav3", "uav4"}) {
    EXPECT_EQ(world[started]["condition"].as<std::string>(), "service_started") << started;
  }
  for (const char* node : {"monitor", "uav3", "uav4"}) {
    EXPECT_EQ(entry(services[node], "depends_on")["discovery"]["condition"].as<std::string>(),
              "service_healthy") << node;
  }
  EXPECT_FALSE(services["discovery"]["depends_on"]);
}

TEST(ComposeFile, HealthyMeansJoinedTheMission) {
  const YAML::Node services = YAML::Load(compose_file(team_of({1})))["services"];
  for (const char* node : {"monitor", "uav1", "world"}) {
    const std::vector<std::string> test = strings(entry(services[node], "healthcheck")["test"]);
    EXPECT_EQ(test, (std::vector<std::string>{"CMD", "grep", "-qxE", "briefed|flying|holding", kStatusFile}))
        << node;
  }
  // The server: listening on its UDP port, 11811 = 0x2E23.
  const std::vector<std::string> server = strings(services["discovery"]["healthcheck"]["test"]);
  EXPECT_EQ(server.back(), "/proc/net/udp");
  EXPECT_NE(std::find(server.begin(), server.end(), ":2E23 "), server.end());
  // AND it is stopped the way it ends cleanly
  EXPECT_EQ(services["discovery"]["stop_signal"].as<std::string>(), "SIGINT");
}

TEST(ComposeFile, NetworkIsInternal) {
  const YAML::Node file = YAML::Load(compose_file(team_of({1, 2})));
  EXPECT_TRUE(file["networks"]["swarm"]["internal"].as<bool>());
  for (const auto& service : file["services"]) {
    EXPECT_EQ(strings(entry(service.second, "networks")), std::vector<std::string>{"swarm"})
        << service.first.as<std::string>();
  }
}

TEST(ComposeFile, WorldGetsTheScenarioItsOptionsAndTheVariables) {
  // GIVEN a scenario outside the image, with a seed and an override holding '$' and '"'
  ComposeSpec spec = team_of({1});
  spec.scenario = "/scenario/my mission.yaml";
  spec.scenario_mount = "/home/me/missions";
  spec.world_arguments = {"--seed", "7", "--set", "name=a$b\"c"};
  const YAML::Node world = YAML::Load(compose_file(spec))["services"]["world"];
  const std::vector<std::string> cmd = strings(world["command"]);
  ASSERT_GE(cmd.size(), 2u);
  EXPECT_EQ(cmd[1], "/scenario/my mission.yaml");
  EXPECT_TRUE(has_pair(cmd, "--mode", "${MODE:-realtime}"));
  EXPECT_TRUE(has_pair(cmd, "--rate", "${RATE:-5}"));
  EXPECT_TRUE(has_pair(cmd, "--seed", "7"));
  // THEN compose reads the '$' as itself ($$), not as a variable
  EXPECT_TRUE(has_pair(cmd, "--set", "name=a$$b\"c"));
  EXPECT_EQ(strings(world["volumes"]), std::vector<std::string>{"/home/me/missions:/scenario:ro"});
}

TEST(ComposeFile, NoScenarioFileMeansTheWorldsEmbeddedMission) {
  ComposeSpec spec = team_of({1, 2});
  spec.scenario.clear();
  const std::vector<std::string> cmd = strings(YAML::Load(compose_file(spec))["services"]["world"]["command"]);
  ASSERT_GE(cmd.size(), 2u);
  EXPECT_EQ(cmd[0], "uavcov-world");
  EXPECT_EQ(cmd[1], "--mode");
}

TEST(ComposeFile, ReportGoesToTheRunsVolumeUnderTheMissionsName) {
  const YAML::Node monitor = YAML::Load(compose_file(team_of({1})))["services"]["monitor"];
  EXPECT_TRUE(has_pair(strings(monitor["command"]), "--out", "/runs/team-4"));
  EXPECT_EQ(strings(monitor["volumes"]), std::vector<std::string>{"${RUNS:-./runs}:/runs"});
}

TEST(ComposeName, KeepsWhatComposeAcceptsAndReplacesTheRest) {
  EXPECT_EQ(compose_name("fig9"), "fig9");
  EXPECT_EQ(compose_name("Team_4 (rollout)"), "team_4--rollout-");
}

}  // namespace
}  // namespace uavcov::tools
