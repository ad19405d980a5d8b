// uavcov sweep: tau over the cartesian product of --set ranges and seeds, in process.
#include "checked_options.hpp"
#include "commands.hpp"
#include "plot_script.hpp"
#include "report_files.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "sweep.hpp"

#include <chrono>
#include <fstream>
#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

int sweep_command(const std::vector<std::string>& args) {
  std::string scenario_file;
  std::vector<std::string> sets;
  options::Unsigned seeds{10};
  options::Unsigned jobs{default_threads()};
  std::string out;
  bool quiet = false, no_plot = false, keep_runs = false;
  po::options_description options(
      "uavcov sweep SCENARIO --set key=FIRST:LAST:STEP [--set ...] [options]");
  options.add_options()
      ("help,h", "show this help")
      ("scenario", po::value(&scenario_file), "scenario YAML file")
      ("set", po::value(&sets)->composing(),
       "key=FIRST:LAST:STEP (inclusive), key=a,b,c, or key=value (fixed); repeatable, the "
       "sweep is the cartesian product")
      ("seeds", po::value(&seeds)->notifier(options::count_in("--seeds", 1, options::kMaxSeeds)),
       "seeds 1..N for every combination (default 10)")
      ("jobs,j", po::value(&jobs)->notifier(options::count_in("--jobs", 1, options::kMaxJobs)),
       "worker threads (default: the number of cores)")
      ("out", po::value(&out), "output folder (default: sweeps/<scenario>-<first key>)")
      ("keep-runs", po::bool_switch(&keep_runs), "also write every run's report folder under OUT/runs")
      ("no-plots", po::bool_switch(&no_plot), "write the CSV only")
      ("quiet,q", po::bool_switch(&quiet), "no progress, only the summary");
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options
              << "\nWrites OUT/sweep.csv (one row per run) and OUT/sweep.{png,svg} (tau against the "
                 "first swept key).\nExample: uavcov sweep scenarios/fig9.yaml --set uav.vmax=0.5:2.0:0.25 --seeds 10\n";
    return kExitOk;
  }
  if (scenario_file.empty()) {
    std::cerr << "uavcov sweep: give a scenario file (e.g. scenarios/fig9.yaml)\n";
    return kExitUsage;
  }
  std::vector<SweepAxis> axes;
  std::vector<std::string> fixed_overrides;
  try {
    for (const std::string& s : sets) {
      SweepAxis axis = parse_sweep_axis(s);
      if (axis.values.size() == 1) {
        fixed_overrides.push_back(axis.key + "=" + axis.values.front());
      } else {
        axes.push_back(std::move(axis));
      }
    }
  } catch (const SweepSyntaxError& e) {
    std::cerr << "uavcov sweep: " << e.what() << "\n";
    return kExitUsage;
  }
  if (axes.empty()) {
    std::cerr << "uavcov sweep: nothing to sweep: give at least one --set key=FIRST:LAST:STEP or "
                 "key=a,b\n";
    return kExitUsage;
  }
  try {
    if (out.empty()) {
      out = "sweeps/" + std::filesystem::path(scenario_file).stem().string() + "-" + axes.front().key;
    }
    const std::filesystem::path folder(out);
    const auto start = std::chrono::steady_clock::now();
    BatchProgressDisplay progress("sweep", quiet);
    const std::vector<SweepRun> runs = run_sweep(scenario_file, fixed_overrides, axes, seeds.value,
                                                 static_cast<unsigned>(jobs.value),
                                                 std::ref(progress), keep_runs ? folder / "runs" : "");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::filesystem::create_directories(folder);
    const std::filesystem::path csv = folder / "sweep.csv";
    {
      std::ofstream f(csv, std::ios::binary | std::ios::trunc);
      f << sweep_csv(axes, runs);
      if (!f) throw std::runtime_error("cannot write " + csv.string());
    }
    std::size_t failed = 0;
    for (const SweepRun& r : runs) {
      if (!r.result.error.empty()) {
        if (failed++ == 0) std::cerr << "uavcov sweep: a run failed: " << r.result.error << "\n";
      }
    }
    print_sweep_table(std::cout, axes, runs);
    std::cout << "  " << runs.size() << " runs in " << fixed(wall, 2) << " s on " << jobs.value
              << " thread" << (jobs.value > 1 ? "s" : "") << "; csv: " << csv.string() << "\n";
    if (!no_plot) {
      run_plot_script({"sweep", "--out", (folder / "sweep").string(), csv.string()});
      if (!quiet) std::cout << "  plot: " << (folder / "sweep.png").string() << "\n";
    }
    return failed ? kExitFailure : kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov sweep: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
