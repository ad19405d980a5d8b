// uavcov-world: parses options, builds the world node (common/nodes/world_node) and runs it over
// the DDS bus.
#include "checked_options.hpp"
#include "default_mission.hpp"
#include "exit_status.hpp"
#include "node_shell.hpp"
#include "version.hpp"
#include "scenario_loader.hpp"
#include "terrain_factory.hpp"
#include "world_node.hpp"

#include <boost/program_options.hpp>

#include <iostream>
#include <random>
#include <sstream>

namespace po = boost::program_options;

namespace {

std::string make_mission_id(const std::string& name) {
  std::random_device device;
  std::ostringstream id;
  id << name << '-' << std::hex << (static_cast<std::uint64_t>(device()) << 32 | device());
  return id.str();
}

}  // namespace

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  std::string scenario_file;
  std::vector<std::string> overrides;
  std::string mode = "lockstep";
  uavcov::nodes::WorldConfig config;
  uavcov::shell::ShellOptions shell;
  po::options_description options(
      "uavcov-world [SCENARIO] [options]\n\n"
      "Loads a scenario (default: the embedded figure 9 mission), publishes the mission on the\n"
      "bus, waits for the UAVs of its roster (uavcov-uav --id N) and a monitor, then flies it.\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("scenario", po::value(&scenario_file), "scenario YAML file (docs/scenario.md)")
      ("seed", po::value<uavcov::options::Unsigned>(), "seed (overrides the file's)")
      ("set", po::value(&overrides)->composing(), "override a scenario key: --set uav.vmax=0.5")
      ("mode", po::value(&mode)->default_value("lockstep"),
       "lockstep: as fast as the team answers, deterministic; realtime: paced by the wall clock")
      ("rate",
       po::value(&config.rate)->default_value(1.0)->notifier(uavcov::options::positive("--rate")),
       "real time: simulated seconds per wall-clock second")
      ("start-timeout",
       po::value(&config.start_timeout)
           ->default_value(60.0)
           ->notifier(uavcov::options::seconds_at_least_zero("--start-timeout")),
       "seconds to wait for the roster's UAVs before starting with those present")
      ("monitor-wait",
       po::value(&config.monitor_wait)
           ->default_value(30.0)
           ->notifier(uavcov::options::seconds_at_least_zero("--monitor-wait")),
       "lockstep: seconds to wait for a monitor before tick 0 (0: do not wait)")
      ("barrier-timeout",
       po::value(&config.barrier_timeout)
           ->default_value(1.0)
           ->notifier(uavcov::options::positive("--barrier-timeout")),
       "lockstep: seconds a tick waits for a silent UAV before going on without it");
  uavcov::shell::add_shell_options(options, shell);
  po::positional_options_description positional;
  positional.add("scenario", 1);
  uavcov::wire::BusOptions bus_options;
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    if (vm.count("version")) {
      std::cout << uavcov::shell::version_text("uavcov-world") << '\n';
      return 0;
    }
    po::notify(vm);
    uavcov::shell::check_shell_options(shell);
    if (vm.count("seed")) {
      overrides.push_back("seed=" + std::to_string(vm["seed"].as<uavcov::options::Unsigned>().value));
    }
    const auto parsed = uavcov::parse_enum<uavcov::TimeMode>(mode);
    if (!parsed) throw po::error("--mode must be lockstep or realtime, got '" + mode + "'");
    config.mode = *parsed;
    bus_options = uavcov::wire::to_bus_options(shell.bus, "world", "uavcov-world");
    bus_options.shm_segment_bytes = 32u << 20;  // the terrain grid goes out in one message
  } catch (const std::exception& e) {
    std::cerr << "uavcov-world: " << e.what() << "\n";
    return uavcov::kExitUsage;
  }
  try {
    config.scenario = scenario_file.empty()
                          ? uavcov::load_scenario_text(uavcov::default_mission_yaml(),
                                                       uavcov::kDefaultMissionName, overrides)
                          : uavcov::load_scenario_file(scenario_file, overrides);
  } catch (const uavcov::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return uavcov::kExitUsage;
  }
  try {
    config.terrain = uavcov::make_terrain(config.scenario);
    config.mission_id = make_mission_id(config.scenario.name);
    uavcov::shell::StderrLog log("world", shell.log);
    uavcov::shell::SteadyTimebase time;
    uavcov::wire::DdsBus bus(bus_options, stop.doorbell(), log);
    uavcov::nodes::WorldNode node(std::move(config), bus, time, log);
    return uavcov::shell::run(node, bus, stop, time, shell);
  } catch (const std::exception& e) {
    std::cerr << "uavcov-world: " << e.what() << "\n";
    return uavcov::kExitFailure;
  }
}
