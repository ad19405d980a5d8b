// uavcov replay: a recording (`uavcov run --record`, `uavcov-monitor --record`) fed through the
// monitor node offline (tools/record/replay.hpp); writes the report folder the live monitor
// wrote.
#include "commands.hpp"
#include "mcap_reader.hpp"
#include "node_shell.hpp"
#include "replay.hpp"
#include "report_files.hpp"
#include "report_plots.hpp"
#include "scenario_options.hpp"

#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

int replay_command(const std::vector<std::string>& args) {
  std::string file, out;
  bool quiet = false, no_plots = false;
  po::options_description options("uavcov replay FILE.mcap [options]");
  options.add_options()
      ("help,h", "show this help")
      ("recording", po::value(&file), "the MCAP file a monitor recorded")
      ("out", po::value(&out), "report folder (default: runs/<mission id>-replay)")
      ("no-plots", po::bool_switch(&no_plots), "do not draw snapshots.{png,svg}")
      ("quiet,q", po::bool_switch(&quiet), "print only errors and the summary");
  bool help = false;
  if (!parse_command_line(args, options, "recording", &help)) return kExitUsage;
  if (help) {
    std::cout << options << R"(
Runs the monitor again on what a live monitor recorded: the same samples, decoded and validated
as on the bus, at the same times, with its timers run when the live monitor ran them. The report
folder it writes is the live monitor's (visits.csv byte for byte). Exit status: 0 done, 1 the
recording held no complete tick, 2 not a readable uavcov recording.
)";
    return kExitOk;
  }
  if (file.empty()) {
    std::cerr << "uavcov replay: which recording? (uavcov replay FILE.mcap)\n";
    return kExitUsage;
  }
  shell::LogOptions log_options;
  log_options.quiet = quiet;
  shell::StderrLog log("uavcov replay", log_options);
  record::ReplayResult replay;
  try {
    replay = record::replay_recording(file, log);
  } catch (const mcap::FormatError& e) {
    std::cerr << "uavcov replay: " << e.what() << "\n";
    return kExitUsage;
  } catch (const record::ReplayError& e) {
    std::cerr << "uavcov replay: " << e.what() << "\n";
    return kExitUsage;
  }
  if (!replay.complete_file) {
    log.warning(file + " has no summary (its monitor did not close it): replayed what it holds");
  }
  if (!replay.report) {
    std::cerr << "uavcov replay: " << file << " holds no complete tick: nothing to report\n";
    return kExitFailure;
  }
  try {
    if (out.empty()) out = "runs/" + replay.mission_id + "-replay";
    write_report_folder(out, *replay.report);
    const bool plotted = no_plots || plot_report_folder(out, *replay.report, "uavcov replay");
    print_summary(std::cout, *replay.report);
    if (!quiet) {
      std::cout << "  replayed " << replay.samples << " samples and " << replay.events
                << " monitor wake-ups; report: " << out << "/report.md\n";
    }
    return plotted ? kExitOk : kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "uavcov replay: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
