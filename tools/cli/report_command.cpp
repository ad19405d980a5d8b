// uavcov report DIR: reads a report folder back (common/report report_reader.hpp), (re)draws its
// plots and rewrites its report.html from the typed report.
#include "commands.hpp"
#include "report_files.hpp"
#include "report_plots.hpp"
#include "report_reader.hpp"
#include "scenario_options.hpp"

#include <filesystem>
#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

int report_command(const std::vector<std::string>& args) {
  std::string folder;
  bool no_plots = false;
  po::options_description options("uavcov report DIR [options]");
  options.add_options()("help,h", "show this help")("folder", po::value(&folder), "report folder")(
      "no-plots", po::bool_switch(&no_plots), "only rewrite report.html");
  bool help = false;
  if (!parse_command_line(args, options, "folder", &help)) return kExitUsage;
  if (help) {
    std::cout << options << "\nDraws DIR/snapshots.{png,svg} and writes DIR/report.html from the "
                            "folder's report.json, visits.csv, gaps.csv, losses.csv and "
                            "trajectories.csv.\n";
    return kExitOk;
  }
  if (folder.empty() || !std::filesystem::is_regular_file(std::filesystem::path(folder) / "report.json")) {
    std::cerr << "uavcov report: " << (folder.empty() ? std::string("give a report folder")
                                                      : folder + " has no report.json: not a report folder")
              << "\n";
    return kExitUsage;
  }
  try {
    const MissionReport report = read_report_folder(folder);
    int status = kExitOk;
    if (no_plots) {
      write_run_report_html(folder, report);
    } else if (!plot_report_folder(folder, report, "uavcov report")) {
      status = kExitFailure;
    }
    std::cout << (std::filesystem::path(folder) / "report.html").string() << "\n";
    return status;
  } catch (const ReportReadError& e) {
    std::cerr << "uavcov report: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov report: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
