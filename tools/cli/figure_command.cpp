// uavcov figure N: regenerates figure N (6-12) of the paper from the shipped scenarios: the
// missions in process over seeds 1..S, then the plots (tools/plot/uavcov_plot.py) and a page.
#include "batch_runner.hpp"
#include "commands.hpp"
#include "plot_script.hpp"
#include "report_files.hpp"
#include "report_html.hpp"
#include "resources.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace uavcov::tools {

namespace {

enum class FigureKind { snapshots, coverage_path, tau_against_limits };

struct FigureSpec {
  int number;
  const char* scenario;  // file in the scenario folder
  FigureKind kind;
  const char* title;
  const char* paper;     // what the paper reports, for the page and docs/results.md
};

// Section 5 of the paper. Figures 7 and 12 carry no number in the text, only a comparison.
const FigureSpec kFigures[] = {
    {6, "fig6.yaml", FigureKind::snapshots, "Figure 6: one UAV, Algorithm 1, flat ground",
     "max revisit time about 160 s"},
    {7, "fig7.yaml", FigureKind::coverage_path,
     "Figure 7: one UAV on a complete coverage path, against Algorithm 1 (figure 6)",
     "a much larger revisit time than the proposed method (no number given)"},
    {8, "fig8.yaml", FigureKind::snapshots, "Figure 8: two UAVs, Algorithm 2, flat ground",
     "max revisit time about 100 s"},
    {9, "fig9.yaml", FigureKind::snapshots,
     "Figure 9: two UAVs, Algorithm 3 (Voronoi partition), flat ground",
     "max revisit time about 80 s"},
    {10, "fig10.yaml", FigureKind::snapshots, "Figure 10: one UAV, Algorithm 1, uneven terrain",
     "largest revisit time about 165 s (target 5)"},
    {11, "fig11.yaml", FigureKind::snapshots, "Figure 11: two UAVs, Algorithm 3, uneven terrain",
     "no number given"},
    {12, "fig12.yaml", FigureKind::tau_against_limits,
     "Figure 12: tau against Vmax (and against Umax), two UAVs, Algorithm 3",
     "tau decreases significantly as Vmax grows; Umax has only a slight effect"},
};

// The sweeps of figure 12: Vmax as in the paper, Umax around the paper's 0.2 rad/s.
constexpr const char* kVmaxRange = "uav.vmax=0.5:2.0:0.25";
constexpr const char* kUmaxRange = "uav.umax=0.1:0.5:0.05";

struct FigureRequest {
  int number = 0;
  fs::path out;
  std::uint64_t seeds = 10;
  std::optional<double> duration;
  std::vector<std::string> overrides;
  fs::path scenario_dir;
  unsigned jobs = 1;
  bool quiet = false;
};

std::vector<std::string> run_overrides(const FigureRequest& r) {
  std::vector<std::string> o = r.overrides;
  if (r.duration) o.push_back("duration=" + fixed(*r.duration, 3));
  return o;
}

std::string seed_folder(std::uint64_t seed) {
  char name[32];
  std::snprintf(name, sizeof name, "seed-%02llu", static_cast<unsigned long long>(seed));
  return name;
}

std::vector<BatchJob> seed_jobs(const fs::path& scenario, const FigureRequest& r,
                                const fs::path& folder) {
  std::vector<BatchJob> jobs;
  for (std::uint64_t s = 1; s <= r.seeds; ++s) {
    std::vector<std::string> o = run_overrides(r);
    o.push_back("seed=" + std::to_string(s));
    jobs.push_back({load_scenario_file(scenario.string(), o), folder / seed_folder(s)});
  }
  return jobs;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct TauSummary {
  double median = 0.0, min = 0.0, max = 0.0;
};

TauSummary summarise(const std::vector<BatchResult>& results) {
  std::vector<double> taus;
  for (const BatchResult& r : results) taus.push_back(r.report.max_revisit);
  if (taus.empty()) return {};
  return {median_of(taus), *std::min_element(taus.begin(), taus.end()),
          *std::max_element(taus.begin(), taus.end())};
}

void check_results(const std::vector<BatchResult>& results) {
  for (const BatchResult& r : results) {
    if (!r.error.empty()) throw std::runtime_error("a run failed: " + r.error);
  }
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

// tau.csv: one row per seed, tau and every target's tau_j.
std::string tau_csv(const std::vector<BatchResult>& results) {
  std::ostringstream out;
  out << "seed,tau_s";
  if (!results.empty()) {
    for (const TargetReport& t : results.front().report.targets) out << ",tau_target_" << t.truth.id << "_s";
  }
  out << '\n';
  for (const BatchResult& r : results) {
    out << r.report.seed << ',' << fixed(r.report.max_revisit, 3);
    for (const TargetReport& t : r.report.targets) out << ',' << fixed(t.truth.max_gap, 3);
    out << '\n';
  }
  return out.str();
}

// The page's table of tau by seed (id "tau-table", which the Chromium test looks for), with a
// link to every run's own report.
std::string seed_table(const std::vector<BatchResult>& results, const std::string& runs_folder) {
  std::ostringstream b;
  b << "<table id=\"tau-table\">\n<tr><th>seed</th><th>&tau; (s)</th>";
  if (!results.empty()) {
    for (const TargetReport& t : results.front().report.targets) {
      b << "<th>&tau;<sub>" << t.truth.id << "</sub> (s)</th>";
    }
  }
  b << "<th>visits</th><th>report</th></tr>\n";
  for (const BatchResult& r : results) {
    int visits = 0;
    for (const TargetReport& t : r.report.targets) visits += t.truth.visits;
    const std::string link = runs_folder + "/" + seed_folder(r.report.seed) + "/report.html";
    b << "<tr><td>" << r.report.seed << "</td><td>" << fixed(r.report.max_revisit, 1) << "</td>";
    for (const TargetReport& t : r.report.targets) {
      const bool worst = std::abs(t.truth.max_gap - r.report.max_revisit) < 1e-9;
      b << "<td>" << (worst ? "<b>" : "") << fixed(t.truth.max_gap, 1) << (worst ? "</b>" : "")
        << "</td>";
    }
    b << "<td>" << visits << "</td><td><a href=\"" << html_escape(link) << "\">run</a></td></tr>\n";
  }
  const TauSummary s = summarise(results);
  b << "<tr class=\"worst\"><td>median (range)</td><td>" << fixed(s.median, 1) << " (" << fixed(s.min, 1)
    << "&ndash;" << fixed(s.max, 1) << ")</td></tr>\n</table>\n";
  return b.str();
}

std::string figure_image(int number) {
  const std::string stem = "figure" + std::to_string(number);
  return "<p><a href=\"" + stem + ".svg\"><img src=\"" + stem + ".png\" alt=\"figure " +
         std::to_string(number) + "\"></a></p>\n";
}

std::string page_header(const FigureSpec& f, const FigureRequest& r) {
  std::ostringstream b;
  b << "<h1>" << html_escape(f.title) << "</h1>\n<p class=\"sub\">" << r.seeds << " seeds"
    << (r.duration ? ", " + fixed(*r.duration, 0) + " s missions" : std::string()) << " &middot; "
    << "the paper: " << html_escape(f.paper) << "</p>\n";
  b << "<p class=\"note\">Made by <code>uavcov figure " << f.number << " --seeds " << r.seeds
    << (r.duration ? " --duration " + fixed(*r.duration, 0) : std::string())
    << "</code>. The paper does not publish its target paths, so ours (scenarios/"
    << html_escape(f.scenario) << ") differ and so do the numbers; docs/results.md compares.</p>\n";
  return b.str();
}

std::vector<std::string> folders_of(const std::vector<BatchJob>& jobs) {
  std::vector<std::string> v;
  for (const BatchJob& j : jobs) v.push_back(j.folder.string());
  return v;
}

void print_tau_line(const char* label, const TauSummary& s) {
  std::cout << "  " << label << "tau median " << fixed(s.median, 1) << " s, range "
            << fixed(s.min, 1) << "-" << fixed(s.max, 1) << " s\n";
}

int snapshots_figure(const FigureSpec& f, const FigureRequest& r, const fs::path& scenario) {
  const std::vector<BatchJob> jobs = seed_jobs(scenario, r, r.out / "runs");
  BatchProgressDisplay progress("figure " + std::to_string(f.number), r.quiet);
  const std::vector<BatchResult> results = run_batch(jobs, r.jobs, std::ref(progress));
  check_results(results);
  write_text(r.out / "tau.csv", tau_csv(results));
  std::vector<std::string> args{"figure", "--out", (r.out / ("figure" + std::to_string(f.number))).string(),
                                "--title", f.title};
  for (const std::string& d : folders_of(jobs)) args.push_back(d);
  run_plot_script(args);
  const std::string body = page_header(f, r) + "<h2>Revisit time by seed</h2>\n" +
                           seed_table(results, "runs") + "<h2>Figure</h2>\n" + figure_image(f.number);
  write_text(r.out / "report.html", html_page(f.title, body));
  print_tau_line("", summarise(results));
  return kExitOk;
}

int coverage_figure(const FigureSpec& f, const FigureRequest& r, const fs::path& scenario) {
  const fs::path baseline_file = r.scenario_dir / "fig6.yaml";
  if (!fs::exists(baseline_file)) {
    throw std::runtime_error("figure 7 compares against " + baseline_file.string() + ", which does not exist");
  }
  std::vector<BatchJob> jobs = seed_jobs(scenario, r, r.out / "runs");
  const std::vector<BatchJob> baseline = seed_jobs(baseline_file, r, r.out / "baseline");
  jobs.insert(jobs.end(), baseline.begin(), baseline.end());
  BatchProgressDisplay progress("figure 7", r.quiet);
  std::vector<BatchResult> all = run_batch(jobs, r.jobs, std::ref(progress));
  check_results(all);
  const std::vector<BatchResult> path_runs(all.begin(), all.begin() + static_cast<long>(r.seeds));
  const std::vector<BatchResult> base_runs(all.begin() + static_cast<long>(r.seeds), all.end());
  write_text(r.out / "tau.csv", tau_csv(path_runs));
  write_text(r.out / "tau-baseline.csv", tau_csv(base_runs));
  std::vector<std::string> args{"coverage", "--out", (r.out / "figure7").string(), "--title", f.title,
                                "--baseline-label", "Algorithm 1 (figure 6)", "--baseline"};
  for (std::size_t i = 0; i < baseline.size(); ++i) args.push_back(baseline[i].folder.string());
  args.push_back("--");
  for (std::uint64_t i = 0; i < r.seeds; ++i) args.push_back(jobs[i].folder.string());
  run_plot_script(args);
  const TauSummary p = summarise(path_runs), b = summarise(base_runs);
  std::ostringstream body;
  body << page_header(f, r) << "<h2>Coverage path: revisit time by seed</h2>\n"
       << seed_table(path_runs, "runs") << "<h2>Algorithm 1 (figure 6): revisit time by seed</h2>\n"
       << seed_table(base_runs, "baseline") << "<p>Median &tau;: coverage path " << fixed(p.median, 1)
       << " s against " << fixed(b.median, 1) << " s for Algorithm 1.</p>\n<h2>Figure</h2>\n"
       << figure_image(7);
  write_text(r.out / "report.html", html_page(f.title, body.str()));
  print_tau_line("coverage path: ", p);
  print_tau_line("Algorithm 1:   ", b);
  return kExitOk;
}

// Medians per swept value, as an HTML table.
std::string sweep_table(const SweepAxis& axis, const std::vector<SweepRun>& runs, const char* id) {
  std::map<std::string, std::vector<double>> taus;
  for (const SweepRun& run : runs) taus[run.point.values.front()].push_back(run.result.report.max_revisit);
  std::ostringstream b;
  b << "<table id=\"" << id << "\">\n<tr><th>" << html_escape(axis.key)
    << "</th><th>&tau; median (s)</th><th>min (s)</th><th>max (s)</th></tr>\n";
  for (const std::string& v : axis.values) {
    const auto& t = taus[v];
    b << "<tr><td>" << html_escape(v) << "</td><td>" << fixed(median_of(t), 1) << "</td><td>"
      << fixed(*std::min_element(t.begin(), t.end()), 1) << "</td><td>"
      << fixed(*std::max_element(t.begin(), t.end()), 1) << "</td></tr>\n";
  }
  b << "</table>\n";
  return b.str();
}

// Largest minus smallest median over the swept values: how much tau moves with the parameter.
double median_spread(const std::vector<SweepRun>& runs) {
  std::map<std::string, std::vector<double>> taus;
  for (const SweepRun& run : runs) taus[run.point.values.front()].push_back(run.result.report.max_revisit);
  std::vector<double> medians;
  for (const auto& [v, t] : taus) medians.push_back(median_of(t));
  return *std::max_element(medians.begin(), medians.end()) - *std::min_element(medians.begin(), medians.end());
}

int limits_figure(const FigureSpec& f, const FigureRequest& r, const fs::path& scenario) {
  const SweepAxis vmax = parse_sweep_axis(kVmaxRange);
  const SweepAxis umax = parse_sweep_axis(kUmaxRange);
  const std::vector<std::string> fixed_overrides = run_overrides(r);
  BatchProgressDisplay progress_v("figure 12, Vmax", r.quiet);
  const auto v_runs = run_sweep(scenario.string(), fixed_overrides, {vmax}, r.seeds, r.jobs, std::ref(progress_v));
  BatchProgressDisplay progress_u("figure 12, Umax", r.quiet);
  const auto u_runs = run_sweep(scenario.string(), fixed_overrides, {umax}, r.seeds, r.jobs, std::ref(progress_u));
  for (const auto* runs : {&v_runs, &u_runs}) {
    for (const SweepRun& run : *runs) {
      if (!run.result.error.empty()) throw std::runtime_error("a run failed: " + run.result.error);
    }
  }
  write_text(r.out / "sweep-vmax.csv", sweep_csv({vmax}, v_runs));
  write_text(r.out / "sweep-umax.csv", sweep_csv({umax}, u_runs));
  run_plot_script({"tau-pair", "--out", (r.out / "figure12").string(), "--title", f.title,
                   (r.out / "sweep-vmax.csv").string(), (r.out / "sweep-umax.csv").string()});
  const double dv = median_spread(v_runs), du = median_spread(u_runs);
  std::ostringstream finding;
  finding << "Over Vmax " << vmax.values.front() << "&ndash;" << vmax.values.back()
          << " m/s the median &tau; moves by " << fixed(dv, 1) << " s; over Umax "
          << umax.values.front() << "&ndash;" << umax.values.back() << " rad/s by " << fixed(du, 1)
          << " s.";
  std::ostringstream body;
  body << page_header(f, r) << "<h2>Finding</h2>\n<p>" << finding.str() << "</p>\n"
       << "<h2>&tau; against Vmax</h2>\n" << sweep_table(vmax, v_runs, "tau-table")
       << "<h2>&tau; against Umax</h2>\n" << sweep_table(umax, u_runs, "tau-umax-table")
       << "<h2>Figure</h2>\n" << figure_image(12)
       << "<p><a href=\"sweep-vmax.csv\">sweep-vmax.csv</a> &middot; <a href=\"sweep-umax.csv\">"
          "sweep-umax.csv</a></p>\n";
  write_text(r.out / "report.html", html_page(f.title, body.str()));
  print_sweep_table(std::cout, {vmax}, v_runs);
  print_sweep_table(std::cout, {umax}, u_runs);
  std::cout << "  median tau spread: " << fixed(dv, 1) << " s over Vmax, " << fixed(du, 1)
            << " s over Umax\n";
  return kExitOk;
}

}  // namespace

int figure_command(const std::vector<std::string>& args) {
  FigureRequest r;
  std::string out, scenario_dir;
  r.jobs = default_threads();
  po::options_description options("uavcov figure N [options]   (N = 6 ... 12)");
  options.add_options()
      ("help,h", "show this help")
      ("figure", po::value(&r.number), "figure number of the paper, 6 to 12")
      ("out", po::value(&out), "output folder (default: figures/figN)")
      ("seeds", po::value(&r.seeds), "seeds 1..N (default 10, as the paper)")
      ("duration", po::value<double>()->notifier([&r](double d) { r.duration = d; }), "mission length in s (default: the scenario's, 500)")
      ("set", po::value(&r.overrides)->composing(), "override a scenario key in every run (repeatable)")
      ("jobs,j", po::value(&r.jobs), "worker threads (default: the number of cores)")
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
  const FigureSpec* spec = nullptr;
  for (const FigureSpec& f : kFigures) {
    if (f.number == r.number) spec = &f;
  }
  if (spec == nullptr) {
    std::cerr << "uavcov figure: give a figure number from 6 to 12 (the paper's section 5)\n";
    return kExitUsage;
  }
  if (r.seeds < 1 || r.jobs < 1) {
    std::cerr << "uavcov figure: --seeds and --jobs must be at least 1\n";
    return kExitUsage;
  }
  if (r.duration && !(*r.duration > 0.0)) {
    std::cerr << "uavcov figure: --duration must be positive\n";
    return kExitUsage;
  }
  try {
    r.scenario_dir = scenario_dir.empty() ? shipped_path("scenarios", "UAVCOV_SCENARIOS")
                                          : fs::path(scenario_dir);
  } catch (const ResourceError& e) {
    std::cerr << "uavcov figure: scenarios: " << e.what() << "; or pass --scenarios DIR\n";
    return kExitUsage;
  }
  const fs::path scenario = r.scenario_dir / spec->scenario;
  if (!fs::is_regular_file(scenario)) {
    std::cerr << "uavcov figure " << r.number << ": scenario " << scenario.string()
              << " does not exist" << (r.number == 10 || r.number == 11 ? " yet (the uneven-terrain scenarios)" : "")
              << "; pass --scenarios DIR to use another folder\n";
    return kExitUsage;
  }
  r.out = out.empty() ? fs::path("figures") / ("fig" + std::to_string(r.number)) : fs::path(out);
  try {
    fs::create_directories(r.out);
    int status = kExitOk;
    std::cout << spec->title << "\n";
    switch (spec->kind) {
      case FigureKind::snapshots: status = snapshots_figure(*spec, r, scenario); break;
      case FigureKind::coverage_path: status = coverage_figure(*spec, r, scenario); break;
      case FigureKind::tau_against_limits: status = limits_figure(*spec, r, scenario); break;
    }
    std::cout << "  paper: " << spec->paper << "\n  figure: " << (r.out / ("figure" + std::to_string(r.number) + ".png")).string()
              << "\n  page: " << (r.out / "report.html").string() << "\n";
    return status;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov figure " << r.number << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
