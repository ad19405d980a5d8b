// uavcov-monitor: parses options, handles signals, runs the monitor.
#include "bus_options.hpp"
#include "monitor_node.hpp"
#include "stop_signal.hpp"

#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  uavcov::monitor::MonitorConfig config;
  std::string out;
  uavcov::wire::BusCommandLine bus;
  po::options_description options(
      "uavcov-monitor [options]\n\n"
      "Listens to the bus, computes coverage and revisit statistics from ground truth, prints\n"
      "live progress, and writes the report folder when the mission ends (or on Ctrl-C).\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("out", po::value(&out), "report folder (default: runs/<mission id>)")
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
    config.out = out;
    config.bus = uavcov::wire::to_bus_options(bus, "monitor", "uavcov-monitor");
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return 2;
  }
  try {
    uavcov::monitor::MonitorNode node(std::move(config), stop);
    return node.run();
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return 1;
  }
}
