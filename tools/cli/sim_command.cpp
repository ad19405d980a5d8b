// uavcov sim: one process, no DDS. World, UAVs and recorder exchange messages exactly as the
// lockstep protocol does, so this is the reference the distributed run must match.
#include "commands.hpp"
#include "mission_runner.hpp"
#include "report_files.hpp"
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
  bool quiet = false;
  po::options_description options("uavcov sim [SCENARIO] [options]");
  options.add_options()("help,h", "show this help");
  add_scenario_options(options, scenario_options);
  options.add_options()
      ("out", po::value(&out), "report folder (default: runs/<scenario>-seed<N>)")
      ("quiet,q", po::bool_switch(&quiet), "print only the summary");
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options << "\nWrites report.json, visits.csv, gaps.csv, losses.csv, trajectories.csv and "
                            "report.md into the report folder.\n";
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
    print_summary(std::cout, report);
    if (!quiet) std::cout << "  report: " << out << "/report.md\n";
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov sim: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
