// uavcov-monitor: parses options, builds the monitor node (common/nodes/monitor_node), runs it
// over the DDS bus, and writes its report folder; with --record, records what it read
// (tools/record); with --foxglove, serves a live view (tools/foxglove).
#include "exit_status.hpp"
#include "foxglove_server.hpp"
#include "live_view.hpp"
#include "monitor_node.hpp"
#include "node_shell.hpp"
#include "recorder.hpp"
#include "version.hpp"
#include "report_files.hpp"
#include "report_format.hpp"

#include <boost/program_options.hpp>

#include <unistd.h>

#include <iostream>
#include <optional>

namespace po = boost::program_options;

int main(int argc, char** argv) {
  uavcov::wire::StopSignal stop;  // first: before any thread exists
  uavcov::nodes::MonitorConfig config;
  std::string out;
  std::filesystem::path record_file;
  int foxglove_port = -1;
  std::string foxglove_address;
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
      ("out", po::value(&out),
       "report folder (default: runs/<mission id>); given, its checkpoint.txt keeps the "
       "statistics as they come, and a monitor restarted with the same --out carries on from it")
      ("record", po::value(&record_file),
       "record every sample the monitor reads, as it came off the wire, into this MCAP file "
       "(open it in Foxglove; `uavcov replay FILE` runs the monitor on it again)")
      ("foxglove", po::value(&foxglove_port),
       "serve a live view of the mission on this port, over the Foxglove WebSocket protocol "
       "(Foxglove: Open connection, ws://ADDRESS:PORT; 0: any free port, logged)")
      ("foxglove-address", po::value(&foxglove_address)->default_value("127.0.0.1"),
       "the address the live view listens on (0.0.0.0: every interface)")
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
    if (vm.count("foxglove") && (foxglove_port < 0 || foxglove_port > 65535)) {
      throw std::invalid_argument("--foxglove: a port from 0 to 65535, got " +
                                  std::to_string(foxglove_port));
    }
    bus_options = uavcov::wire::to_bus_options(shell.bus, "monitor", "uavcov-monitor");
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return uavcov::kExitUsage;
  }
  uavcov::shell::StderrLog log("monitor", shell.log);
  config.progress_period = isatty(STDERR_FILENO) != 0 ? 0.5 : 5.0;
  std::optional<uavcov::foxglove::Server> server;
  std::optional<uavcov::foxglove::LiveView> view;
  int clients_told = 0;
  if (foxglove_port >= 0) {
    try {
      server.emplace(foxglove_address, static_cast<std::uint16_t>(foxglove_port), "uavcov-monitor",
                     uavcov::foxglove::view_channels());
    } catch (const std::exception& e) {
      std::cerr << "uavcov-monitor: --foxglove: " << e.what() << "\n";
      return uavcov::kExitUsage;
    }
    view.emplace(*server);
    config.on_tick = [&](const uavcov::nodes::MonitorTick& tick) {
      view->on_tick(tick);
      if (const int clients = server->clients(); clients != clients_told) {
        clients_told = clients;
        log.info("live view: " + std::to_string(clients) + " client(s) connected");
      }
    };
    log.info("live view on ws://" + foxglove_address + ":" + std::to_string(server->port()) +
             " (Foxglove: Open connection)");
  }
  // While recording, the monitor's clock is the recording's (recorder.hpp says why).
  uavcov::shell::SteadyTimebase steady;
  std::optional<uavcov::record::RecordingTimebase> recording_time;
  std::optional<uavcov::record::Recorder> recorder;
  if (!record_file.empty()) {
    try {
      recorder.emplace(record_file, config, recording_time.emplace(), log);
    } catch (const std::exception& e) {
      std::cerr << "uavcov-monitor: --record: " << e.what() << "\n";
      return uavcov::kExitUsage;
    }
  }
  const uavcov::nodes::Timebase& time =
      recording_time ? static_cast<const uavcov::nodes::Timebase&>(*recording_time) : steady;
  try {
    // With a folder known before the mission, the statistics go to its checkpoint as they come:
    // a monitor restarted with the same --out after a crash carries on from them.
    if (!out.empty()) {
      std::filesystem::create_directories(out);
      config.checkpoint = std::filesystem::path(out) / uavcov::kCheckpointFile;
    }
    uavcov::wire::DdsBus bus(bus_options, stop.doorbell(), log);
    if (recorder) bus.tap([&](const auto& sample) { recorder->sample(sample); });
    uavcov::nodes::MonitorNode node(config, bus, time, log);
    std::optional<uavcov::record::RecordedNode> recording_node;
    uavcov::nodes::Node& driven = recorder ? recording_node.emplace(node, *recorder)
                                           : static_cast<uavcov::nodes::Node&>(node);
    // Batches of about 8 ticks (a clock and a truth sample each), well inside the world's 32-tick
    // window: with one wake-up per sample the monitor took more CPU than a UAV and halved the
    // lockstep rate on 2 cores (measured 1400 against 2670 ticks/s without it).
    uavcov::shell::run(driven, bus, stop, time, shell, {16, 0.02});
    bool recorded = true;
    if (recorder) {
      try {
        recorder->close();
        log.info("recorded " + std::to_string(recorder->samples()) + " samples into " +
                 recorder->file().string());
      } catch (const std::exception& e) {
        log.error("the recording " + recorder->file().string() + " is incomplete: " + e.what());
        recorded = false;
      }
    }
    auto report = node.report(node.ended_at());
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
    // The viewers get the mission's last tick before the connections close.
    if (server) server->shutdown(2.0);
    return recorded ? uavcov::kExitOk : uavcov::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return uavcov::kExitFailure;
  }
}
