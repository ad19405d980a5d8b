// uavcov-monitor: parses options, builds the monitor node (common/nodes/monitor_node), runs it
// over the DDS bus, and writes its report folder.
#include "exit_status.hpp"
#include "monitor_node.hpp"
#include "node_shell.hpp"
#include "version.hpp"
#include "report_files.hpp"
#include "report_format.hpp"

#include <boost/program_options.hpp>

#include <unistd.h>

#include <iostream>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  uavcov::nodes::MonitorConfig config;
  std::string out;
  bool no_summary = false;
  uavcov::shell::ShellOptions shell;
  po::options_description options(
      "uavcov-monitor [options]\n\n"
      "Listens to the bus, computes coverage and revisit statistics from ground truth, prints\n"
      "live progress, and writes the report folder when the mission ends (or on Ctrl-C); then\n"
      "prints the summary uavcov sim and uavcov run print, on stdout.\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("out", po::value(&out), "report folder (default: runs/<mission id>)")
      ("no-summary", po::bool_switch(&no_summary),
       "do not print the end-of-run summary on stdout (uavcov run prints it itself)");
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
      std::cout << uavcov::shell::version_text("uavcov-monitor") << '\n';
      return 0;
    }
    po::notify(vm);
    uavcov::shell::check_shell_options(shell);
    bus_options = uavcov::wire::to_bus_options(shell.bus, "monitor", "uavcov-monitor");
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return uavcov::kExitUsage;
  }
  try {
    uavcov::shell::StderrLog log("monitor", shell.log);
    uavcov::shell::SteadyTimebase time;
    config.progress_period = isatty(STDERR_FILENO) != 0 ? 0.5 : 5.0;
    uavcov::wire::DdsBus bus(bus_options, stop.doorbell(), log);
    uavcov::nodes::MonitorNode node(config, bus, time, log);
    // Batches of about 8 ticks (a clock and a truth sample each), well inside the world's 32-tick
    // window: with one wake-up per sample the monitor took more CPU than a UAV and halved the
    // lockstep rate on 2 cores (measured 1400 against 2670 ticks/s without it).
    uavcov::shell::run(node, bus, stop, time, shell, {16, 0.02});
    auto report = node.report(time.now());
    if (!report) {
      log.error("no complete tick was received: nothing to report");
      return uavcov::kExitFailure;
    }
    const std::filesystem::path folder =
        out.empty() ? std::filesystem::path("runs") / node.mission()->mission_id
                    : std::filesystem::path(out);
    uavcov::write_report_folder(folder, *report);
    log.info("report written to " + folder.string() + " (tau = " +
             uavcov::fixed(report->max_revisit, uavcov::report_decimals::kSeconds) + " s)");
    if (!no_summary) {
      std::cout << uavcov::summary_text(*report) << "  report: " << (folder / "report.md").string()
                << std::endl;
    }
    return uavcov::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return uavcov::kExitFailure;
  }
}
