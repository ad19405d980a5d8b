// uavcov-uav: parses options, handles signals, runs one UAV.
#include "bus_options.hpp"
#include "stop_signal.hpp"
#include "uav_node.hpp"

#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  uavcov::agents::UavConfig config;
  uavcov::wire::BusCommandLine bus;
  po::options_description options(
      "uavcov-uav --id N [options]\n\n"
      "One UAV of the team. It needs only its id and the domain: the mission, its limits and\n"
      "the terrain come from uavcov-world over the bus. Start it before or after the world.\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("id", po::value(&config.id)->required(), "this UAV's id in the mission roster")
      ("vmax", po::value<double>(), "override this UAV's maximum speed, m/s")
      ("umax", po::value<double>(), "override this UAV's maximum turn rate, rad/s")
      ("id-check", po::value(&config.identity_check)->default_value(1.0),
       "seconds spent looking for another process already flying this id before starting; "
       "0 skips the check (uavcov run does: it gives every UAV its own id)")
      ("quiet,q", po::bool_switch(&config.quiet), "print only errors");
  uavcov::wire::add_bus_options(options, bus);
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(vm);
    if (config.id <= 0) throw po::error("--id must be a positive integer");
    if (!(config.identity_check >= 0.0)) throw po::error("--id-check must be 0 or more seconds");
    if (vm.count("vmax")) config.agent.vmax = vm["vmax"].as<double>();
    if (vm.count("umax")) config.agent.umax = vm["umax"].as<double>();
    if ((config.agent.vmax && !(*config.agent.vmax > 0.0)) ||
        (config.agent.umax && !(*config.agent.umax > 0.0))) {
      throw po::error("--vmax and --umax must be positive");
    }
    config.bus = uavcov::wire::to_bus_options(bus, "uav" + std::to_string(config.id),
                                              "uavcov-uav-" + std::to_string(config.id));
  } catch (const std::exception& e) {
    std::cerr << "uavcov-uav: " << e.what() << "\n";
    return 2;
  }
  try {
    uavcov::agents::UavNode node(std::move(config), stop);
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "uavcov-uav: " << e.what() << "\n";
    return 1;
  }
}
