// uavcov-world: parses options, handles signals, runs the world node.
#include "bus_options.hpp"
#include "default_mission.hpp"
#include "scenario_loader.hpp"
#include "stop_signal.hpp"
#include "world_node.hpp"

#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  std::string scenario_file;
  std::vector<std::string> overrides;
  std::string mode = "lockstep";
  uavcov::world::WorldConfig config;
  uavcov::wire::BusCommandLine bus;
  po::options_description options(
      "uavcov-world [SCENARIO] [options]\n\n"
      "Loads a scenario (default: the embedded figure 9 mission), publishes the mission on the\n"
      "bus, waits for the UAVs of its roster (uavcov-uav --id N) and a monitor, then flies it.\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("scenario", po::value(&scenario_file), "scenario YAML file (docs/scenario.md)")
      ("seed", po::value<std::uint64_t>(), "seed (overrides the file's)")
      ("set", po::value(&overrides)->composing(), "override a scenario key: --set uav.vmax=0.5")
      ("mode", po::value(&mode)->default_value("lockstep"),
       "lockstep: as fast as the team answers, deterministic; realtime: paced by the wall clock")
      ("rate", po::value(&config.rate)->default_value(1.0),
       "real time: simulated seconds per wall-clock second")
      ("start-timeout", po::value(&config.start_timeout)->default_value(60.0),
       "seconds to wait for the roster's UAVs before starting with those present")
      ("monitor-wait", po::value(&config.monitor_wait)->default_value(30.0),
       "lockstep: seconds to wait for a monitor before tick 0 (0: do not wait)")
      ("barrier-timeout", po::value(&config.barrier_timeout)->default_value(1.0),
       "lockstep: seconds a tick waits for a silent UAV before going on without it")
      ("quiet,q", po::bool_switch(&config.quiet), "print only errors");
  uavcov::wire::add_bus_options(options, bus);
  po::positional_options_description positional;
  positional.add("scenario", 1);
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(vm);
    if (vm.count("seed")) overrides.push_back("seed=" + std::to_string(vm["seed"].as<std::uint64_t>()));
    if (mode == "lockstep") {
      config.mode = uavcov::wire::TimeMode::lockstep;
    } else if (mode == "realtime") {
      config.mode = uavcov::wire::TimeMode::realtime;
    } else {
      throw po::error("--mode must be lockstep or realtime, got '" + mode + "'");
    }
    if (!(config.rate > 0.0)) throw po::error("--rate must be positive");
    if (config.barrier_timeout <= 0.0 || config.start_timeout < 0.0 || config.monitor_wait < 0.0) {
      throw po::error("timeouts must be positive");
    }
    config.bus = uavcov::wire::to_bus_options(bus, "world", "uavcov-world");
    config.bus.shm_segment_bytes = 32u << 20;  // the terrain grid goes out in one message
  } catch (const std::exception& e) {
    std::cerr << "uavcov-world: " << e.what() << "\n";
    return 2;
  }
  try {
    config.scenario = scenario_file.empty()
                          ? uavcov::load_scenario_text(uavcov::default_mission_yaml(),
                                                       uavcov::kDefaultMissionName, overrides)
                          : uavcov::load_scenario_file(scenario_file, overrides);
  } catch (const uavcov::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    uavcov::world::WorldNode node(std::move(config), stop);
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "uavcov-world: " << e.what() << "\n";
    return 1;
  }
}
