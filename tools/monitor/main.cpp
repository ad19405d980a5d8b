// uavcov-monitor: parses options, builds the monitor node (common/nodes/monitor_node), runs it
// over the DDS bus, and writes its report folder; with --record, records what it read
// (tools/record).
#include "exit_status.hpp"
#include "monitor_node.hpp"
#include "node_shell.hpp"
#include "recorder.hpp"
#include "report_files.hpp"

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
  uavcov::shell::ShellOptions shell;
  po::options_description options(
      "uavcov-monitor [options]\n\n"
      "Listens to the bus, computes coverage and revisit statistics from ground truth, prints\n"
      "live progress, and writes the report folder when the mission ends (or on Ctrl-C).\n\n"
      "Options");
  options.add_options()
      ("help,h", "show this help")
      ("out", po::value(&out), "report folder (default: runs/<mission id>)")
      ("record", po::value(&record_file),
       "record every sample the monitor reads, as it came off the wire, into this MCAP file "
       "(open it in Foxglove; `uavcov replay FILE` runs the monitor on it again)");
  uavcov::shell::add_shell_options(options, shell);
  uavcov::wire::BusOptions bus_options;
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << '\n';
      return 0;
    }
    po::notify(vm);
    bus_options = uavcov::wire::to_bus_options(shell.bus, "monitor", "uavcov-monitor");
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return uavcov::kExitUsage;
  }
  uavcov::shell::StderrLog log("monitor", shell.quiet);
  config.progress_period = isatty(STDERR_FILENO) != 0 ? 0.5 : 5.0;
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
             std::to_string(report->max_revisit) + " s)");
    return recorded ? uavcov::kExitOk : uavcov::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "uavcov-monitor: " << e.what() << "\n";
    return uavcov::kExitFailure;
  }
}
