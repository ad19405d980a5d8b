// uavcov sim: one process, no DDS. World, UAVs and recorder exchange messages exactly as the
// lockstep protocol does, so this is the reference the distributed run must match.
#include "commands.hpp"
#include "mission_runner.hpp"
#include "report_files.hpp"
#include "report_plots.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "terrain_factory.hpp"

#include <chrono>
#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

int sim_command(const std::vector<std::string>& args) {
  ScenarioOptions scenario_options;
  std::string out;
  bool quiet = false, no_plots = false;
  po::options_description options("uavcov sim [SCENARIO] [options]");
  options.add_options()("help,h", "show this help");
  add_scenario_options(options, scenario_options);
  options.add_options()
      ("out", po::value(&out), "report folder (default: runs/<scenario>-seed<N>)")
      ("no-plots", po::bool_switch(&no_plots), "do not draw snapshots.{png,svg} (uavcov report DIR draws them later)")
      ("quiet,q", po::bool_switch(&quiet), "print only the summary");
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options << "\nWrites report.json, visits.csv, gaps.csv, losses.csv, trajectories.csv, "
                            "report.md, report.html and the plots (snapshots.png, .svg) into the report folder.\n";
    return kExitOk;
  }
  try {
    const Scenario scenario = load_with_options(scenario_options);
    const auto terrain = make_terrain(scenario);
    if (out.empty()) out = "runs/" + scenario.name + "-seed" + std::to_string(scenario.seed);
    const auto start = std::chrono::steady_clock::now();
    MissionReport report = run_in_process(scenario, terrain);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.counters["wall_time_s"] = wall;
    write_report_folder(out, report);
    // The plots come after the data files, so that a plot that fails leaves a complete report.
    const bool plotted = no_plots || plot_report_folder(out, report, "uavcov sim");
    print_summary(std::cout, report);
    if (!quiet) std::cout << "  report: " << out << "/report.md\n";
    return plotted ? kExitOk : kExitFailure;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov sim: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
