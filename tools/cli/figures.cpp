#include "figures.hpp"

#include "plot_script.hpp"
#include "report_files.hpp"
#include "report_html.hpp"
#include "resources.hpp"
#include "scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace uavcov::tools {

const std::vector<FigureSpec>& paper_figures() {
  // Section 5 of the paper. Figures 7 and 12 carry no number in the text, only a comparison.
  static const std::vector<FigureSpec> figures = {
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
  return figures;
}

const FigureSpec* find_figure(int number) {
  for (const FigureSpec& f : paper_figures()) {
    if (f.number == number) return &f;
  }
  return nullptr;
}

fs::path default_scenario_dir() { return shipped_path("scenarios", "UAVCOV_SCENARIOS"); }

std::vector<std::string> run_overrides(const FigureRequest& r) {
  std::vector<std::string> o = r.overrides;
  if (r.duration) o.push_back("duration=" + fixed(*r.duration, 3));
  return o;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TauSummary summarise(const std::vector<double>& taus) {
  if (taus.empty()) return {};
  return {median_of(taus), *std::min_element(taus.begin(), taus.end()),
          *std::max_element(taus.begin(), taus.end())};
}

TauSummary summarise(const std::vector<BatchResult>& results) {
  std::vector<double> taus;
  for (const BatchResult& r : results) taus.push_back(r.report.max_revisit);
  return summarise(taus);
}

namespace {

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
    jobs.push_back(
        {load_scenario_file(scenario.string(), o), r.plots ? folder / seed_folder(s) : fs::path()});
  }
  return jobs;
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
    for (const TargetReport& t : results.front().report.targets) {
      out << ",tau_target_" << t.truth.id << "_s";
    }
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
  b << "<tr class=\"worst\"><td>median (range)</td><td>" << fixed(s.median, 1) << " ("
    << fixed(s.min, 1) << "&ndash;" << fixed(s.max, 1) << ")</td></tr>\n</table>\n";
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

// Medians per swept value, as an HTML table.
std::string sweep_table(const SweepAxis& axis, const std::vector<SweepRun>& runs, const char* id) {
  std::map<std::string, std::vector<double>> taus;
  for (const SweepRun& run : runs) {
    taus[run.point.values.front()].push_back(run.result.report.max_revisit);
  }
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
  for (const SweepRun& run : runs) {
    taus[run.point.values.front()].push_back(run.result.report.max_revisit);
  }
  std::vector<double> medians;
  for (const auto& [v, t] : taus) medians.push_back(median_of(t));
  return *std::max_element(medians.begin(), medians.end()) -
         *std::min_element(medians.begin(), medians.end());
}

}  // namespace

fs::path scenario_file(const FigureRequest& r, const std::string& name) {
  const fs::path file = r.scenario_dir / name;
  if (!fs::is_regular_file(file)) {
    throw MissingScenarioError("scenario " + file.string() +
                               " does not exist; pass --scenarios DIR to use another folder");
  }
  return file;
}

FigurePlan plan_figure(const FigureSpec& f, const FigureRequest& r) {
  FigurePlan plan;
  plan.spec = &f;
  const fs::path scenario = scenario_file(r, f.scenario);
  const std::string stem = (r.out / ("figure" + std::to_string(f.number))).string();
  switch (f.kind) {
    case FigureKind::snapshots:
      plan.jobs = seed_jobs(scenario, r, r.out / "runs");
      plan.first_part = plan.jobs.size();
      plan.plot_args = {"figure", "--out", stem, "--title", f.title};
      for (const std::string& d : folders_of(plan.jobs)) plan.plot_args.push_back(d);
      break;
    case FigureKind::coverage_path: {
      // Against Algorithm 1 on the same targets: figure 6.
      const fs::path baseline = scenario_file(r, "fig6.yaml");
      plan.jobs = seed_jobs(scenario, r, r.out / "runs");
      plan.first_part = plan.jobs.size();
      const std::vector<BatchJob> base = seed_jobs(baseline, r, r.out / "baseline");
      plan.jobs.insert(plan.jobs.end(), base.begin(), base.end());
      plan.plot_args = {"coverage", "--out", stem, "--title", f.title, "--baseline-label",
                        "Algorithm 1 (figure 6)", "--baseline"};
      for (const BatchJob& job : base) plan.plot_args.push_back(job.folder.string());
      plan.plot_args.push_back("--");
      for (std::size_t i = 0; i < plan.first_part; ++i) {
        plan.plot_args.push_back(plan.jobs[i].folder.string());
      }
      break;
    }
    case FigureKind::tau_against_limits:
      plan.vmax =
          plan_sweep(scenario.string(), run_overrides(r), {parse_sweep_axis(kVmaxRange)}, {1, r.seeds});
      plan.umax =
          plan_sweep(scenario.string(), run_overrides(r), {parse_sweep_axis(kUmaxRange)}, {1, r.seeds});
      plan.jobs = plan.vmax.jobs;
      plan.first_part = plan.jobs.size();
      plan.jobs.insert(plan.jobs.end(), plan.umax.jobs.begin(), plan.umax.jobs.end());
      plan.plot_args = {"tau-pair", "--out", stem, "--title", f.title,
                        (r.out / "sweep-vmax.csv").string(), (r.out / "sweep-umax.csv").string()};
      break;
  }
  return plan;
}

FigureResults finish_figure(const FigurePlan& plan, const FigureRequest& r,
                            std::vector<BatchResult> results, PlotScript* plot) {
  const auto draw = [&] {
    if (plot != nullptr) {
      plot->run();
    } else {
      run_plot_script(plan.plot_args);
    }
  };
  check_results(results);
  if (results.size() != plan.jobs.size()) {
    throw std::logic_error("finish_figure: results do not match the plan");
  }
  const FigureSpec& f = *plan.spec;
  fs::create_directories(r.out);
  const auto split = results.begin() + static_cast<long>(plan.first_part);
  FigureResults out;
  switch (f.kind) {
    case FigureKind::snapshots: {
      out.runs = std::move(results);
      write_text(r.out / "tau.csv", tau_csv(out.runs));
      if (!r.plots) break;
      draw();
      const std::string body = page_header(f, r) + "<h2>Revisit time by seed</h2>\n" +
                               seed_table(out.runs, "runs") + "<h2>Figure</h2>\n" +
                               figure_image(f.number);
      write_text(r.out / "report.html", html_page(f.title, body));
      break;
    }
    case FigureKind::coverage_path: {
      out.runs.assign(std::make_move_iterator(results.begin()), std::make_move_iterator(split));
      out.baseline.assign(std::make_move_iterator(split), std::make_move_iterator(results.end()));
      write_text(r.out / "tau.csv", tau_csv(out.runs));
      write_text(r.out / "tau-baseline.csv", tau_csv(out.baseline));
      if (!r.plots) break;
      draw();
      const TauSummary p = summarise(out.runs), b = summarise(out.baseline);
      std::ostringstream body;
      body << page_header(f, r) << "<h2>Coverage path: revisit time by seed</h2>\n"
           << seed_table(out.runs, "runs")
           << "<h2>Algorithm 1 (figure 6): revisit time by seed</h2>\n"
           << seed_table(out.baseline, "baseline") << "<p>Median &tau;: coverage path "
           << fixed(p.median, 1) << " s against " << fixed(b.median, 1)
           << " s for Algorithm 1.</p>\n<h2>Figure</h2>\n"
           << figure_image(7);
      write_text(r.out / "report.html", html_page(f.title, body.str()));
      break;
    }
    case FigureKind::tau_against_limits: {
      const SweepAxis vmax = parse_sweep_axis(kVmaxRange);
      const SweepAxis umax = parse_sweep_axis(kUmaxRange);
      out.vmax =
          sweep_runs(plan.vmax, std::vector<BatchResult>(std::make_move_iterator(results.begin()),
                                                         std::make_move_iterator(split)));
      out.umax =
          sweep_runs(plan.umax, std::vector<BatchResult>(std::make_move_iterator(split),
                                                         std::make_move_iterator(results.end())));
      write_text(r.out / "sweep-vmax.csv", sweep_csv({vmax}, out.vmax));
      write_text(r.out / "sweep-umax.csv", sweep_csv({umax}, out.umax));
      if (!r.plots) break;
      draw();
      const double dv = median_spread(out.vmax), du = median_spread(out.umax);
      std::ostringstream finding;
      finding << "Over Vmax " << vmax.values.front() << "&ndash;" << vmax.values.back()
              << " m/s the median &tau; moves by " << fixed(dv, 1) << " s; over Umax "
              << umax.values.front() << "&ndash;" << umax.values.back() << " rad/s by "
              << fixed(du, 1) << " s.";
      std::ostringstream body;
      body
          << page_header(f, r) << "<h2>Finding</h2>\n<p>" << finding.str() << "</p>\n"
          << "<h2>&tau; against Vmax</h2>\n"
          << sweep_table(vmax, out.vmax, "tau-table") << "<h2>&tau; against Umax</h2>\n"
          << sweep_table(umax, out.umax, "tau-umax-table") << "<h2>Figure</h2>\n"
          << figure_image(12)
          << "<p><a href=\"sweep-vmax.csv\">sweep-vmax.csv</a> &middot; <a href=\"sweep-umax.csv\">"
             "sweep-umax.csv</a></p>\n";
      write_text(r.out / "report.html", html_page(f.title, body.str()));
      break;
    }
  }
  return out;
}

double median_tau_spread(const std::vector<SweepRun>& runs) { return median_spread(runs); }

}  // namespace uavcov::tools
