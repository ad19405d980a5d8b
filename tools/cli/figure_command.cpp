// uavcov figure N: regenerates figure N (6-12) of the paper from the shipped scenarios: the
// missions in process over seeds 1..S, then the plots (tools/plot/uavcov_plot.py) and a page
// (figures.hpp).
#include "checked_options.hpp"
#include "commands.hpp"
#include "figures.hpp"
#include "plot_script.hpp"
#include "report_files.hpp"
#include "resources.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"

#include <iostream>
#include <optional>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace uavcov::tools {

namespace {

void print_tau_line(const char* label, const TauSummary& s) {
  std::cout << "  " << label << "tau median " << fixed(s.median, 1) << " s, range "
            << fixed(s.min, 1) << "-" << fixed(s.max, 1) << " s\n";
}

void print_figure_summary(const FigureSpec& f, const FigureResults& results) {
  switch (f.kind) {
    case FigureKind::snapshots: print_tau_line("", summarise(results.runs)); break;
    case FigureKind::coverage_path:
      print_tau_line("coverage path: ", summarise(results.runs));
      print_tau_line("Algorithm 1:   ", summarise(results.baseline));
      break;
    case FigureKind::tau_against_limits:
      print_sweep_table(std::cout, {parse_sweep_axis(kVmaxRange)}, results.vmax);
      print_sweep_table(std::cout, {parse_sweep_axis(kUmaxRange)}, results.umax);
      std::cout << "  median tau spread: " << fixed(median_tau_spread(results.vmax), 1)
                << " s over Vmax, " << fixed(median_tau_spread(results.umax), 1) << " s over Umax\n";
      break;
  }
}

}  // namespace

int figure_command(const std::vector<std::string>& args) {
  FigureRequest r;
  int number = 0;
  std::string out, scenario_dir;
  options::Unsigned jobs{default_threads()};
  options::Unsigned seeds{r.seeds};
  po::options_description options("uavcov figure N [options]   (N = 6 ... 12)");
  options.add_options()
      ("help,h", "show this help")
      ("figure", po::value(&number), "figure number of the paper, 6 to 12")
      ("out", po::value(&out), "output folder (default: figures/figN)")
      ("seeds", po::value(&seeds)->notifier(options::count_in("--seeds", 1, options::kMaxSeeds)),
       "seeds 1..N (default 10, as the paper)")
      ("duration",
       po::value<double>()->notifier([&r, check = options::positive("--duration")](double d) {
         check(d);
         r.duration = d;
       }),
       "mission length in s (default: the scenario's, 500)")
      ("set", po::value(&r.overrides)->composing(), "override a scenario key in every run (repeatable)")
      ("jobs,j", po::value(&jobs)->notifier(options::count_in("--jobs", 1, options::kMaxJobs)),
       "worker threads (default: the number of cores)")
      ("scenarios", po::value(&scenario_dir),
       "folder of fig6.yaml ... fig12.yaml (default: $UAVCOV_SCENARIOS, else the shipped ones "
       "in share/uavcov/scenarios beside uavcov's bin/)")
      ("quiet,q", po::bool_switch(&r.quiet), "no progress, only the summary");
  bool help = false;
  if (!parse_command_line(args, options, "figure", &help)) return kExitUsage;
  if (help) {
    std::cout << options << "\nWrites OUT/figureN.{png,svg}, OUT/report.html, the tau CSVs and one "
                            "report folder per run under OUT/runs.\n";
    return kExitOk;
  }
  const FigureSpec* spec = find_figure(number);
  if (spec == nullptr) {
    std::cerr << "uavcov figure: give a figure number from 6 to 12 (the paper's section 5)\n";
    return kExitUsage;
  }
  r.seeds = seeds.value;
  for (const std::string& o : r.overrides) {
    if (o.substr(0, o.find('=')) == "seed") {
      // Each run's seed is its number in 1..--seeds: a seed set here would be overridden.
      std::cerr << "uavcov figure: --set " << o << ": the figure flies seeds 1..N; give N with --seeds\n";
      return kExitUsage;
    }
  }
  try {
    r.scenario_dir = scenario_dir.empty() ? default_scenario_dir() : fs::path(scenario_dir);
  } catch (const ResourceError& e) {
    std::cerr << "uavcov figure: scenarios: " << e.what() << "; or pass --scenarios DIR\n";
    return kExitUsage;
  }
  for (const char* needed : {spec->scenario, spec->number == 7 ? "fig6.yaml" : spec->scenario}) {
    const fs::path scenario = r.scenario_dir / needed;
    if (!fs::is_regular_file(scenario)) {
      std::cerr << "uavcov figure " << number << ": scenario " << scenario.string()
                << " does not exist; pass --scenarios DIR to use another folder\n";
      return kExitUsage;
    }
  }
  r.out = out.empty() ? fs::path("figures") / ("fig" + std::to_string(number)) : fs::path(out);
  try {
    const FigurePlan plan = plan_figure(*spec, r);
    std::cout << spec->title << "\n";
    std::optional<PlotScript> plot;
    if (r.plots) plot.emplace(plan.plot_args);  // loads matplotlib while the missions fly
    BatchProgressDisplay progress("figure " + std::to_string(number), r.quiet);
    const FigureResults results =
        finish_figure(plan, r, run_batch(plan.jobs, static_cast<unsigned>(jobs.value), std::ref(progress)),
                      plot ? &*plot : nullptr);
    print_figure_summary(*spec, results);
    std::cout << "  paper: " << spec->paper << "\n  figure: " << (r.out / ("figure" + std::to_string(number) + ".png")).string()
              << "\n  page: " << (r.out / "report.html").string() << "\n";
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const MissingScenarioError& e) {
    std::cerr << "uavcov figure " << number << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov figure " << number << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
