// uavcov-uav: parses options, builds one UAV node (common/nodes/uav_node) and runs it over the
// DDS bus.
#include "checked_options.hpp"
#include "exit_status.hpp"
#include "node_shell.hpp"
#include "version.hpp"
#include "uav_node.hpp"

#include <boost/program_options.hpp>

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
      ("vmax", po::value<double>()->notifier(uavcov::options::positive("--vmax")),
       "override this UAV's maximum speed, m/s (at most the mission's: teammates drop states "
       "that fly faster)")
      ("umax", po::value<double>()->notifier(uavcov::options::positive("--umax")),
       "override this UAV's maximum turn rate, rad/s")
      ("id-check",
       po::value(&config.identity_check)
           ->default_value(1.0)
           ->notifier(uavcov::options::seconds_at_least_zero("--id-check")),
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
    if (vm.count("vmax")) config.agent.vmax = vm["vmax"].as<double>();
    if (vm.count("umax")) config.agent.umax = vm["umax"].as<double>();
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
