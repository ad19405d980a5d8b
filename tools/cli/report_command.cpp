// uavcov report DIR: (re)draws the plots of an existing report folder and its report.html.
#include "commands.hpp"
#include "plot_script.hpp"
#include "report_html.hpp"
#include "scenario_options.hpp"

#include <filesystem>
#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

int report_command(const std::vector<std::string>& args) {
  std::string folder;
  bool no_plot = false;
  po::options_description options("uavcov report DIR [options]");
  options.add_options()("help,h", "show this help")("folder", po::value(&folder), "report folder")(
      "no-plot", po::bool_switch(&no_plot), "only rewrite report.html");
  bool help = false;
  if (!parse_command_line(args, options, "folder", &help)) return kExitUsage;
  if (help) {
    std::cout << options << "\nDraws DIR/snapshots.{png,svg} and writes DIR/report.html from the "
                            "folder's report.json, gaps.csv, visits.csv and trajectories.csv.\n";
    return kExitOk;
  }
  if (folder.empty() || !std::filesystem::is_regular_file(std::filesystem::path(folder) / "report.json")) {
    std::cerr << "uavcov report: " << (folder.empty() ? std::string("give a report folder")
                                                      : folder + " has no report.json: not a report folder")
              << "\n";
    return kExitUsage;
  }
  int status = kExitOk;
  if (!no_plot) {
    try {
      run_plot_script({"run", folder});
    } catch (const PlotError& e) {
      // The page is still worth writing: it links only the plots that exist.
      std::cerr << "uavcov report: " << e.what() << "\n";
      status = kExitFailure;
    }
  }
  try {
    write_run_report_html(folder);
  } catch (const std::exception& e) {
    std::cerr << "uavcov report: " << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << (std::filesystem::path(folder) / "report.html").string() << "\n";
  return status;
}

}  // namespace uavcov::tools
