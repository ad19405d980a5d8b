// uavcov-uav: parses options, builds one UAV node (common/nodes/uav_node) and runs it over the
// DDS bus.
#include "exit_status.hpp"
#include "node_shell.hpp"
#include "version.hpp"
#include "uav_node.hpp"

#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  uavcov::nodes::UavConfig config;
  uavcov::shell::ShellOptions shell;
  po::options_description options(
      "uavcov-uav --id N [options]\n\n"
      "One UAV of the team. It needs only its id and the domain: the mission, its limits and\n"
      "the terrain come from uavcov-world over the bus. Start it before or after the world.\n\n"
      "Exit status: 0 the mission flown to its end (or stopped by a signal), 1 a failure, 2 bad\n"
      "usage, an id that is not in the roster, or one that another process already flies.\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("id", po::value(&config.id)->required(), "this UAV's id in the mission roster")
      ("vmax", po::value<double>(), "override this UAV's maximum speed, m/s")
      ("umax", po::value<double>(), "override this UAV's maximum turn rate, rad/s")
      ("id-check", po::value(&config.identity_check)->default_value(1.0),
       "seconds spent looking for another process already flying this id before starting; "
       "0 skips the check (uavcov run does: it gives every UAV its own id)");
  uavcov::shell::add_shell_options(options, shell);
  uavcov::wire::BusOptions bus_options;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    if (vm.count("version")) {
      std::cout << uavcov::shell::version_text("uavcov-uav") << '\n';
      return 0;
    }
    po::notify(vm);
    uavcov::shell::check_shell_options(shell);
    if (config.id <= 0) throw po::error("--id must be a positive integer");
    if (!(config.identity_check >= 0.0) || !std::isfinite(config.identity_check)) {
      throw po::error("--id-check must be 0 or more seconds");
    }
    if (vm.count("vmax")) config.agent.vmax = vm["vmax"].as<double>();
    if (vm.count("umax")) config.agent.umax = vm["umax"].as<double>();
    const auto positive = [](const std::optional<double>& v) {
      return !v || (*v > 0.0 && std::isfinite(*v));
    };
    if (!positive(config.agent.vmax) || !positive(config.agent.umax)) {
      throw po::error("--vmax and --umax must be positive");
    }
    bus_options = uavcov::wire::to_bus_options(shell.bus, "uav" + std::to_string(config.id),
                                               "uavcov-uav-" + std::to_string(config.id));
  } catch (const std::exception& e) {
    std::cerr << "uavcov-uav: " << e.what() << "\n";
    return uavcov::kExitUsage;
  }
  try {
    config.session = uavcov::shell::random_session();
    uavcov::shell::StderrLog log("uav " + std::to_string(config.id), shell.log);
    uavcov::shell::SteadyTimebase time;
    uavcov::wire::DdsBus bus(bus_options, stop.doorbell(), log);
    uavcov::nodes::UavNode node(config, bus, time, log);
    return uavcov::shell::run(node, bus, stop, time, shell);
  } catch (const std::exception& e) {
    std::cerr << "uavcov-uav: " << e.what() << "\n";
    return uavcov::kExitFailure;
  }
}
