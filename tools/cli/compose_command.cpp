// uavcov compose SCENARIO: writes the compose file of the scenario's swarm, one container per
// process and one UAV service per id of its roster (tools/compose, docker/README.md).
#include "commands.hpp"
#include "compose_file.hpp"
#include "resources.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "terrain_factory.hpp"

#include <fstream>
#include <iostream>
#include <optional>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace uavcov::tools {

namespace {

// `path` relative to `folder` when it lies inside it.
std::optional<fs::path> inside(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  const fs::path f = fs::weakly_canonical(folder, ec);
  if (ec) return std::nullopt;
  const fs::path relative = p.lexically_relative(f);
  if (relative.empty() || *relative.begin() == "..") return std::nullopt;
  return relative;
}

// Where the world's container finds the scenario: the image's copy of a shipped one, else the
// scenario's folder mounted read-only (its elevation file must be in that folder too).
// @throws ScenarioError when the elevation file would be out of the container's reach.
void place_scenario(const Scenario& scenario, const std::string& file, ComposeSpec& spec) {
  if (file.empty()) return;  // the world's embedded default mission
  if (const auto shipped = inside(file, data_folder() / "scenarios")) {
    spec.scenario = std::string(kImageScenarios) + "/" + shipped->string();
    return;
  }
  const fs::path folder = fs::weakly_canonical(fs::absolute(file)).parent_path();
  if (!scenario.terrain.file.empty() && !inside(scenario.terrain.file, folder)) {
    throw ScenarioError(file, 0, "terrain.file",
                        "a file in " + folder.string() + ", the folder the world's container gets",
                        scenario.terrain.file);
  }
  spec.scenario_mount = folder.string();
  spec.scenario = std::string(kScenarioMount) + "/" + fs::path(file).filename().string();
}

}  // namespace

int compose_command(const std::vector<std::string>& args) {
  ScenarioOptions scenario_options;
  std::string out;
  int uavs = 0;
  po::options_description options("uavcov compose [SCENARIO] [options]");
  options.add_options()("help,h", "show this help");
  add_scenario_options(options, scenario_options);
  options.add_options()
      ("uavs", po::value(&uavs), "expect N UAVs in the scenario's roster (an error otherwise)")
      ("out,o", po::value(&out), "write the file here (default: standard output)");
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options << R"(
Writes a compose file for the scenario's swarm: a Fast DDS discovery server, the monitor (its
report in ${RUNS:-./runs}/<mission>), one uav<id> service per UAV id of the roster and the world,
from the image `uavcov` (docker/Dockerfile), on an internal network. A shipped scenario is the
image's own copy; another is mounted from its folder. --seed and --set go to the world.
  uavcov compose scenarios/team4.yaml -o team4.yaml && docker/swarm.py -f team4.yaml
)";
    return kExitOk;
  }
  ComposeSpec spec;
  try {
    const Scenario scenario = load_with_options(scenario_options);
    make_flight_terrain(scenario);  // an unreadable elevation file stops here, not in a container
    for (const UavSpec& uav : scenario.uavs) spec.uav_ids.push_back(uav.id);
    if (uavs != 0 && static_cast<std::size_t>(uavs) != spec.uav_ids.size()) {
      std::string ids;
      for (const int id : spec.uav_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
      std::cerr << "uavcov compose: --uavs " << uavs << ", but the roster of "
                << scenario.source_path << " has " << spec.uav_ids.size() << " (ids " << ids << ")\n";
      return kExitUsage;
    }
    spec.mission = scenario.name;
    spec.project = "uavcov-" + compose_name(scenario.name);
    place_scenario(scenario, scenario_options.file, spec);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov compose: " << e.what() << "\n";
    return kExitFailure;
  }
  if (scenario_options.seed) spec.world_arguments = {"--seed", std::to_string(*scenario_options.seed)};
  for (const std::string& o : scenario_options.overrides) {
    spec.world_arguments.insert(spec.world_arguments.end(), {"--set", o});
  }
  spec.made_by = "uavcov compose";
  for (const std::string& a : args) spec.made_by += " " + a;

  const std::string text = compose_file(spec);
  if (out.empty()) {
    std::cout << text;
    return kExitOk;
  }
  std::ofstream file(out);
  file << text;
  file.close();
  if (!file) {
    std::cerr << "uavcov compose: cannot write " << out << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace uavcov::tools
