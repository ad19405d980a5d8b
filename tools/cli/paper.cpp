#include "paper.hpp"

#include "report_files.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace uavcov::tools {

const std::vector<PaperExperiment>& paper_experiments() {
  // The dearest missions first: the batch hands jobs out in order, and a long one handed out last
  // leaves the other cores idle (`uavcov paper` queues these before the figures).
  static const std::vector<PaperExperiment> experiments = {
      {"team4 rollout", "team4.yaml", {"algorithm=rollout"}, 1, 10},
      {"team4 rollout held-out", "team4.yaml", {"algorithm=rollout"}, 11, 20},
      {"team4 voronoi", "team4.yaml", {"algorithm=voronoi"}, 1, 10},
      {"team4 voronoi held-out", "team4.yaml", {"algorithm=voronoi"}, 11, 20},
      {"fig11 rollout", "fig11.yaml", {"algorithm=rollout"}, 1, 10},
      {"fig11 rollout held-out", "fig11.yaml", {"algorithm=rollout"}, 11, 20},
      {"fig11 voronoi held-out", "fig11.yaml", {"algorithm=voronoi"}, 11, 20},
      {"valley", "dem/valley.yaml", {}, 1, 10},
      {"unknown_fig9", "unknown_fig9.yaml", {}, 1, 10},
      {"random_walk", "random_walk.yaml", {}, 1, 10},
      {"roads", "roads.yaml", {}, 1, 10},
      {"unknown_fig9 z10", "unknown_fig9.yaml", {"camera.altitude=10"}, 1, 10},
      {"random_walk z10", "random_walk.yaml", {"camera.altitude=10"}, 1, 10},
      {"roads z10", "roads.yaml", {"camera.altitude=10"}, 1, 10},
      // clang-format off
      {"random_walk uneven", "random_walk.yaml",
       {"terrain.kind=procedural", "terrain.max_height=8", "terrain.hills=10"}, 1, 20},
      // clang-format on
      {"fig9 rollout", "fig9.yaml", {"algorithm=rollout"}, 1, 10},
      {"fig9 voronoi held-out", "fig9.yaml", {"algorithm=voronoi"}, 11, 20},
      {"fig9 rollout held-out", "fig9.yaml", {"algorithm=rollout"}, 11, 20},
  };
  return experiments;
}

namespace {

constexpr const char* kDash = "–";  // ranges, as the rest of docs/results.md writes them

using Runs = std::vector<BatchResult>;

const Runs& runs_of(const PaperResults& p, const std::string& key) {
  const auto it = p.runs.find(key);
  if (it == p.runs.end() || it->second.empty()) throw std::runtime_error("no runs of " + key);
  return it->second;
}

const FigureResults& figure(const PaperResults& p, int number) {
  const auto it = p.figures.find(number);
  if (it == p.figures.end()) {
    throw std::runtime_error("figure " + std::to_string(number) + " was not run");
  }
  return it->second;
}

// Figure results checked to be what a table says they are.
const Runs& figure_runs(const PaperResults& p, int number, const char* algorithm = nullptr) {
  const Runs& runs = figure(p, number).runs;
  if (runs.empty()) throw std::runtime_error("figure " + std::to_string(number) + " has no runs");
  if (algorithm != nullptr && runs.front().report.algorithm != algorithm) {
    throw std::runtime_error("figure " + std::to_string(number) + " flies " +
                             runs.front().report.algorithm + ", the tables compare it as " +
                             algorithm);
  }
  return runs;
}

std::string s1(double v) { return fixed(v, 1); }

enum class Bold { none, median, all };

// "143.6 s (137.9–153.0)", with the median or all of it bold when asked.
std::string tau_cell(const TauSummary& s, Bold bold = Bold::none) {
  const std::string median = s1(s.median) + " s";
  const std::string range = " (" + s1(s.min) + kDash + s1(s.max) + ")";
  switch (bold) {
    case Bold::none: return median + range;
    case Bold::median: return "**" + median + "**" + range;
    case Bold::all: return "**" + median + range + "**";
  }
  return median + range;
}

std::string tau_cell(const Runs& runs, Bold bold = Bold::none) {
  return tau_cell(summarise(runs), bold);
}

// A count or a median of counts: "7", "7.5".
std::string count_text(double v) { return v == std::floor(v) ? fixed(v, 0) : fixed(v, 1); }

// "−2 %", "+5 %": signed, with the minus sign of the rest of the document.
std::string signed_text(double v, int decimals, const std::string& unit) {
  const std::string magnitude = fixed(std::abs(v), decimals);
  if (magnitude == fixed(0.0, decimals)) return magnitude + unit;
  return (v < 0 ? "−" : "+") + magnitude + unit;
}

std::string percent_change(double from, double to) {
  return signed_text(100.0 * (to - from) / from, 0, " %");
}

// The target that sets tau in one run (the smallest id when two share it).
TargetId worst_target(const MissionReport& r) {
  for (const TargetReport& t : r.targets) {
    if (t.truth.max_gap == r.max_revisit) return t.truth.id;
  }
  return r.targets.empty() ? 0 : r.targets.front().truth.id;
}

std::map<TargetId, int> worst_target_counts(const Runs& runs) {
  std::map<TargetId, int> counts;
  for (const BatchResult& r : runs) ++counts[worst_target(r.report)];
  return counts;
}

// "target 1 (5 seeds), 5 (5 seeds)", most frequent first.
std::string worst_targets_text(const Runs& runs) {
  std::vector<std::pair<int, TargetId>> order;
  for (const auto& [id, n] : worst_target_counts(runs)) order.push_back({-n, id});
  std::sort(order.begin(), order.end());
  std::string text = "target ";
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int n = -order[i].first;
    text += (i ? ", " : "") + std::to_string(order[i].second) + " (" + std::to_string(n) + " seed" +
            (n > 1 ? "s" : "") + ")";
  }
  return text;
}

int seeds_where_target_sets_tau(const Runs& runs, TargetId id) {
  const auto counts = worst_target_counts(runs);
  const auto it = counts.find(id);
  return it == counts.end() ? 0 : it->second;
}

std::string median_visits_text(const Runs& runs) {
  std::map<TargetId, std::vector<double>> visits;
  for (const BatchResult& r : runs) {
    for (const TargetReport& t : r.report.targets) visits[t.truth.id].push_back(t.truth.visits);
  }
  std::string text;
  for (const auto& [id, v] : visits) {
    if (!text.empty()) text += ", ";
    text += count_text(median_of(v));
  }
  return text;
}

int min_target_visits(const Runs& runs) {
  int fewest = std::numeric_limits<int>::max();
  for (const BatchResult& r : runs) {
    for (const TargetReport& t : r.report.targets) fewest = std::min(fewest, t.truth.visits);
  }
  return fewest;
}

// `name` as Markdown code (appended piece by piece: GCC 12 warns falsely on "`" + std::string).
std::string code(const std::string& name) {
  std::string text(1, '`');
  text += name;
  text += '`';
  return text;
}

// A paragraph of generated prose, wrapped at the document's 96 columns (counted in characters,
// not UTF-8 bytes), ending with a newline.
std::string paragraph(const std::string& text) {
  constexpr std::size_t kColumns = 96;
  std::string out, line, word;
  const auto width = [](const std::string& t) {
    std::size_t n = 0;
    for (const char c : t) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    return n;
  };
  std::istringstream words(text);
  while (words >> word) {
    if (!line.empty() && width(line) + 1 + width(word) > kColumns) {
      out += line + "\n";
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += word;
  }
  if (!line.empty()) out += line + "\n";
  return out;
}

// Markdown table rows.
std::string row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) {
    if (!c.empty()) {
      line += ' ';
      line += c;
    }
    line += " |";
  }
  return line + "\n";
}

std::string rule(std::size_t columns, std::size_t left_aligned = 1) {
  std::string line = "|";
  for (std::size_t i = 0; i < columns; ++i) line += i < left_aligned ? " --- |" : " ---: |";
  return line + "\n";
}

std::string per_seed_cells(const Runs& runs,
                           const std::function<std::string(const MissionReport&)>& cell) {
  std::string text;
  for (const BatchResult& r : runs) {
    text += ' ';
    text += cell(r.report);
    text += " |";
  }
  return text;
}

std::string seed_header(const Runs& runs, const std::string& first) {
  std::vector<std::string> cells{first};
  for (const BatchResult& r : runs) cells.push_back(std::to_string(r.report.seed));
  return row(cells) + rule(cells.size(), 1);
}

// ---------------------------------------------------------------- figures 6-12

GeneratedBlock figure6(const PaperResults& p) {
  const Runs& runs = figure_runs(p, 6);
  std::string md = row({"", "τ", "notes"}) + rule(3, 3);
  md += row(
      {"paper", "about 160 s", "target 3 seen 6 times, 1 and 5 five times, 2 and 4 three times"});
  md += row({"ours", tau_cell(runs, Bold::median),
             "τ set by " + worst_targets_text(runs) + "; median visits per target " +
                 median_visits_text(runs)});
  return {"fig6", md};
}

GeneratedBlock figure7(const PaperResults& p) {
  const FigureResults& f = figure(p, 7);
  const TauSummary path = summarise(f.runs), base = summarise(f.baseline);
  std::string md = row({"", "τ coverage path", "τ Algorithm 1"}) + rule(3, 3);
  md += row({"paper", "\"much larger\" than figure 6 (no number)", "about 160 s"});
  md += row({"ours", tau_cell(path, Bold::median), tau_cell(base)});
  const auto counts = worst_target_counts(f.runs);
  const auto most =
      std::max_element(counts.begin(), counts.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  md += "\n" +
        paragraph("The coverage path's median τ is " + fixed(path.median / base.median, 1) +
                  " times Algorithm 1's; the target that sets τ on the coverage path is target " +
                  std::to_string(most->first) + " in " + std::to_string(most->second) + " of " +
                  std::to_string(f.runs.size()) + " seeds.");
  return {"fig7", md};
}

GeneratedBlock figure8(const PaperResults& p) {
  const TauSummary s = summarise(figure_runs(p, 8)), one = summarise(figure_runs(p, 6));
  std::string md = row({"", "τ"}) + rule(2, 2);
  md += row({"paper", "about 100 s"});
  md += row({"ours", tau_cell(s, Bold::median)});
  md += "\n" + paragraph("The second UAV brings the median τ to " +
                         fixed(100.0 * s.median / one.median, 0) +
                         " % of figure 6's (the paper: 100 / 160 = 63 %).");
  return {"fig8", md};
}

GeneratedBlock figure9(const PaperResults& p) {
  const TauSummary s = summarise(figure_runs(p, 9, "voronoi")), two = summarise(figure_runs(p, 8));
  std::string md = row({"", "τ"}) + rule(2, 2);
  md += row({"paper", "about 80 s"});
  md += row({"ours", tau_cell(s, Bold::median)});
  md +=
      "\n" + paragraph("Against figure 8: " + percent_change(two.median, s.median) +
                       " in the median τ (the paper: 80 / 100, −20 %); worst seed " + s1(two.max) +
                       " → " + s1(s.max) + " s, best " + s1(two.min) + " → " + s1(s.min) + " s.");
  return {"fig9", md};
}

GeneratedBlock figure10(const PaperResults& p) {
  const Runs& runs = figure_runs(p, 10);
  const TauSummary flat = summarise(figure_runs(p, 6));
  std::string md = row({"", "τ"}) + rule(2, 2);
  md += row({"paper", "about 165 s, set by target 5"});
  md += row({"ours", tau_cell(runs, Bold::median) + "; target 5 sets τ in " +
                         std::to_string(seeds_where_target_sets_tau(runs, 5)) + " of " +
                         std::to_string(runs.size()) + " seeds"});
  md += "\n" + paragraph("Against figure 6 (flat ground): " +
                         signed_text(summarise(runs).median - flat.median, 1, " s") +
                         " in the median τ (the paper: +5 s).");
  return {"fig10", md};
}

GeneratedBlock figure11(const PaperResults& p) {
  const TauSummary s = summarise(figure_runs(p, 11, "voronoi")),
                   flat = summarise(figure_runs(p, 9));
  std::string md = row({"", "τ"}) + rule(2, 2);
  md += row({"paper", "no number given"});
  md += row({"ours", tau_cell(s, Bold::median)});
  md += "\n" + paragraph("Against figure 9 (flat ground): " + s1(s.median) + " s against " +
                         s1(flat.median) + " s in the median.");
  return {"fig11", md};
}

// Median (and range) of tau at each value of a one-axis sweep, in sweep order.
struct SweepColumn {
  std::string value;
  TauSummary tau;
};

std::vector<SweepColumn> sweep_columns(const std::vector<SweepRun>& runs) {
  std::vector<SweepColumn> columns;
  std::map<std::string, std::vector<double>> by_value;
  for (const SweepRun& r : runs) {
    const std::string& v = r.point.values.front();
    if (!by_value.contains(v)) columns.push_back({v, {}});
    by_value[v].push_back(r.result.report.max_revisit);
  }
  for (SweepColumn& c : columns) c.tau = summarise(by_value[c.value]);
  return columns;
}

GeneratedBlock figure12(const PaperResults& p) {
  const FigureResults& f = figure(p, 12);
  const auto flat_v = sweep_columns(f.vmax), uneven_v = sweep_columns(p.fig11_vmax);
  const auto flat_u = sweep_columns(f.umax), uneven_u = sweep_columns(p.fig11_umax);
  std::string md;
  std::vector<std::string> header{"Vmax (m/s)"}, flat{"fig12 (flat)"}, uneven{"fig11 (uneven)"};
  for (std::size_t i = 0; i < flat_v.size(); ++i) {
    header.push_back(flat_v[i].value);
    flat.push_back(s1(flat_v[i].tau.median) + " (" + s1(flat_v[i].tau.min) + kDash +
                   s1(flat_v[i].tau.max) + ")");
    uneven.push_back(i < uneven_v.size()
                         ? s1(uneven_v[i].tau.median) + " (" + s1(uneven_v[i].tau.min) + kDash +
                               s1(uneven_v[i].tau.max) + ")"
                         : "");
  }
  md += row(header) + rule(header.size(), header.size()) + row(flat) + row(uneven) + "\n";
  header = {"Umax (rad/s)"};
  flat = {"fig12 (flat)"};
  uneven = {"fig11 (uneven)"};
  for (std::size_t i = 0; i < flat_u.size(); ++i) {
    header.push_back(flat_u[i].value);
    flat.push_back(s1(flat_u[i].tau.median));
    uneven.push_back(i < uneven_u.size() ? s1(uneven_u[i].tau.median) : "");
  }
  md += row(header) + rule(header.size(), header.size()) + row(flat) + row(uneven) + "\n";
  // The findings the text discusses, from the same runs.
  const auto median_range = [](const std::vector<SweepColumn>& columns) {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const SweepColumn& c : columns) {
      lo = std::min(lo, c.tau.median);
      hi = std::max(hi, c.tau.median);
    }
    return std::pair{lo, hi};
  };
  const auto seed_spread = [](const std::vector<SweepColumn>& a,
                              const std::vector<SweepColumn>& b) {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const auto* columns : {&a, &b}) {
      for (const SweepColumn& c : *columns) {
        lo = std::min(lo, c.tau.max - c.tau.min);
        hi = std::max(hi, c.tau.max - c.tau.min);
      }
    }
    return std::pair{lo, hi};
  };
  const auto at = [](const std::vector<SweepColumn>& columns, const std::string& value) {
    for (const SweepColumn& c : columns) {
      if (c.value == value) return c.tau.median;
    }
    throw std::runtime_error("figure 12 has no column " + value);
  };
  const auto [fu_lo, fu_hi] = median_range(flat_u);
  const auto [uu_lo, uu_hi] = median_range(uneven_u);
  const auto [spread_lo, spread_hi] = seed_spread(flat_u, uneven_u);
  const auto medians = [&](const std::vector<SweepColumn>& columns) {
    return s1(at(columns, "0.50")) + ", " + s1(at(columns, "1.50")) + ", " +
           s1(at(columns, "2.00"));
  };
  md += paragraph("Median τ at Vmax 0.50, 1.50 and 2.00 m/s: flat " + medians(flat_v) +
                  " s; uneven " + medians(uneven_v) + " s. Over Umax " + flat_u.front().value +
                  kDash + flat_u.back().value + " rad/s the median stays within " + s1(fu_lo) +
                  kDash + s1(fu_hi) + " s flat (spread " + s1(fu_hi - fu_lo) + " s) and " +
                  s1(uu_lo) + kDash + s1(uu_hi) + " s uneven (spread " + s1(uu_hi - uu_lo) +
                  " s), while the range over the seeds at one Umax is " + s1(spread_lo) + kDash +
                  s1(spread_hi) + " s.");
  return {"fig12", md};
}

// ---------------------------------------------------------------- terrain, elevation file

GeneratedBlock terrain_seeds(const PaperResults& p) {
  const Runs& f10 = figure_runs(p, 10);
  const Runs& f11 = figure_runs(p, 11);
  std::string md = seed_header(f10, "seed");
  const auto tau = [](const MissionReport& r) { return s1(r.max_revisit); };
  md += "| fig10 τ (s) |" + per_seed_cells(f10, tau) + "\n";
  md += "| fig11 τ (s) |" + per_seed_cells(f11, tau) + "\n";
  return {"terrain-seeds", md};
}

GeneratedBlock terrain_summary(const PaperResults& p) {
  const Runs& f10 = figure_runs(p, 10);
  const Runs& f11 = figure_runs(p, 11);
  std::string md = row({"", "paper", "ours: median (min" + std::string(kDash) + "max)",
                        "flat counterpart (ours)"}) +
                   rule(4, 4);
  const auto cell = [](const Runs& runs) { return tau_cell(runs, Bold::all); };
  md += row({"figure 10", "about 165 s (target 5)",
             cell(f10) + "; target 5 sets τ in " +
                 std::to_string(seeds_where_target_sets_tau(f10, 5)) + " of " +
                 std::to_string(f10.size()) + " seeds",
             "fig6: " + tau_cell(figure_runs(p, 6))});
  md += row({"figure 11", "no number", cell(f11), "fig9: " + tau_cell(figure_runs(p, 9))});
  std::int64_t occluded = 0;
  std::size_t with_occlusion = 0;
  for (const auto* runs : {&f10, &f11}) {
    for (const BatchResult& r : *runs) {
      occluded += r.report.occluded_moments;
      with_occlusion += r.report.occluded_moments > 0 ? 1 : 0;
    }
  }
  md +=
      "\n" + paragraph("`occluded_moments` over these " + std::to_string(f10.size() + f11.size()) +
                       " runs: " + std::to_string(occluded) + " in all (" +
                       std::to_string(with_occlusion) + " runs with any).");
  return {"terrain-summary", md};
}

GeneratedBlock elevation_file(const PaperResults& p) {
  const Runs& runs = runs_of(p, "valley");
  std::string occluded;
  for (const BatchResult& r : runs) {
    if (!occluded.empty()) occluded += ", ";
    occluded += std::to_string(r.report.occluded_moments);
  }
  std::string md = row({"scenario", "τ median (min" + std::string(kDash) + "max)",
                        "occluded moments, seeds 1" + std::string(kDash) + "10"}) +
                   rule(3, 3);
  md += row({"`dem/valley`", tau_cell(runs), occluded});
  return {"dem-valley", md};
}

// ---------------------------------------------------------------- unknown paths

struct LossTotals {
  int losses = 0, found = 0, never_found = 0;
  std::vector<double> found_search;  // search times of the losses found again
};

LossTotals loss_totals(const Runs& runs) {
  LossTotals t;
  for (const BatchResult& r : runs) {
    t.losses += r.report.loss_summary.losses;
    t.found += r.report.loss_summary.found;
    t.never_found += r.report.loss_summary.never_found;
    for (const TargetLoss& l : r.report.losses) {
      if (l.found) t.found_search.push_back(l.search_time);
    }
  }
  return t;
}

std::string search_cells(const LossTotals& t, bool with_max = true) {
  if (t.found_search.empty()) {
    return with_max ? std::string(kDash) + " | " + kDash : std::string(kDash);
  }
  const std::string median = s1(median_of(t.found_search));
  if (!with_max) return median;
  return median + " | " + s1(*std::max_element(t.found_search.begin(), t.found_search.end()));
}

const char* const kUnknownScenarios[] = {"unknown_fig9", "random_walk", "roads"};

std::string targets_of(const std::string& name) {
  if (name == "unknown_fig9") return "figure 9's paths, unknown";
  if (name == "random_walk") return "random walks, 0.09–0.28 m/s";
  if (name == "roads") return "random turns on a 9-node road grid";
  return "figure 9's paths";
}

GeneratedBlock unknown_summary(const PaperResults& p) {
  std::string md = row({"scenario", "targets", "losses", "found again", "never found",
                        "median search (s)", "max search (s)", "τ median (s)", "τ max (s)"}) +
                   rule(9, 2);
  const auto line = [&](const std::string& label, const std::string& name, const Runs& runs) {
    const LossTotals t = loss_totals(runs);
    const TauSummary s = summarise(runs);
    return row({label, targets_of(name), std::to_string(t.losses), std::to_string(t.found),
                std::to_string(t.never_found), search_cells(t), s1(s.median), s1(s.max)});
  };
  for (const char* name : kUnknownScenarios) md += line(code(name), name, runs_of(p, name));
  md += line("`fig9` (paths known, for comparison)", "fig9", figure_runs(p, 9, "voronoi"));
  // The longest search that ended, and where it was.
  double longest = -1.0;
  std::string where;
  for (const char* name : kUnknownScenarios) {
    for (const BatchResult& r : runs_of(p, name)) {
      for (const TargetLoss& l : r.report.losses) {
        if (l.found && l.search_time > longest) {
          longest = l.search_time;
          where = std::string(name) + " seed " + std::to_string(r.report.seed) + ", target " +
                  std::to_string(l.target) + " lost at " + s1(l.start) + " s";
        }
      }
    }
  }
  if (longest >= 0) {
    md += "\n" + paragraph("The longest search that ended: " + s1(longest) + " s (" + where + ").");
  }
  return {"unknown-summary", md};
}

GeneratedBlock unknown_seeds(const PaperResults& p) {
  std::string md = seed_header(runs_of(p, kUnknownScenarios[0]), "seed");
  for (const char* name : kUnknownScenarios) {
    std::string line = "| ";
    line += name;
    line += " |";
    line += per_seed_cells(runs_of(p, name), [](const MissionReport& r) {
      return s1(r.max_revisit) + "/" + std::to_string(r.loss_summary.losses);
    });
    md += line + "\n";
  }
  return {"unknown-seeds", md};
}

GeneratedBlock unknown_low_altitude(const PaperResults& p) {
  std::string md = row({"scenario, Z = 10 m", "losses", "found again", "never found",
                        "median search (s)", "max search (s)", "τ median (s)"}) +
                   rule(7);
  for (const char* name : kUnknownScenarios) {
    const Runs& runs = runs_of(p, std::string(name) + " z10");
    const LossTotals t = loss_totals(runs);
    md += row({code(name), std::to_string(t.losses), std::to_string(t.found),
               std::to_string(t.never_found), search_cells(t), s1(summarise(runs).median)});
  }
  md += "\n" + paragraph(
                   "Search times are over the losses found again; \"never found\" counts the "
                   "losses still open when "
                   "the mission ends.");
  return {"unknown-z10", md};
}

GeneratedBlock unknown_uneven(const PaperResults& p) {
  const Runs& runs = runs_of(p, "random_walk uneven");
  const LossTotals t = loss_totals(runs);
  std::string md = row({"`random_walk`, procedural ground, seeds 1" + std::string(kDash) + "20",
                        "losses", "found again", "never found", "τ median (s)"}) +
                   rule(5);
  md += row({"search lanes spaced for flat ground (shipped)", std::to_string(t.losses),
             std::to_string(t.found), std::to_string(t.never_found), s1(summarise(runs).median)});
  return {"unknown-uneven", md};
}

// ---------------------------------------------------------------- our planner

struct PlannerCase {
  const char* name;
  const char* label;
  int figure;  // 0: team4, from its own experiments
};

const PlannerCase kPlannerCases[] = {
    {"fig9", "fig9 (2 UAVs, 5 targets, flat)", 9},
    {"fig11", "fig11 (2 UAVs, 5 targets, uneven)", 11},
    {"team4", "team4 (4 UAVs, 20 targets, flat)", 0},
};

const Runs& voronoi_runs(const PaperResults& p, const PlannerCase& c) {
  return c.figure ? figure_runs(p, c.figure, "voronoi")
                  : runs_of(p, std::string(c.name) + " voronoi");
}

GeneratedBlock planner_summary(const PaperResults& p) {
  std::string md = row({"scenario", "Algorithm 3 (`voronoi`)", "ours (`rollout`)", "ratio",
                        "≤ 0.7?", "min visits (A3 / ours)"}) +
                   rule(6, 6);
  for (const PlannerCase& c : kPlannerCases) {
    const Runs& a3 = voronoi_runs(p, c);
    const Runs& ours = runs_of(p, std::string(c.name) + " rollout");
    const double ratio = summarise(ours).median / summarise(a3).median;
    md += row(
        {c.label, tau_cell(a3), tau_cell(ours, Bold::all), fixed(ratio, 2),
         rounded(ratio, 2) <= 0.70 ? "yes" : "no",
         std::to_string(min_target_visits(a3)) + " / " + std::to_string(min_target_visits(ours))});
  }
  return {"planner-summary", md};
}

GeneratedBlock planner_seeds(const PaperResults& p) {
  std::string md = row({"", "τ (s)"}) + rule(2, 2);
  for (const PlannerCase& c : kPlannerCases) {
    for (const bool rollout : {false, true}) {
      const Runs& runs =
          rollout ? runs_of(p, std::string(c.name) + " rollout") : voronoi_runs(p, c);
      std::string taus_text;
      for (const BatchResult& r : runs) {
        if (!taus_text.empty()) taus_text += ' ';
        taus_text += s1(r.report.max_revisit);
      }
      md += row({std::string(c.name) + (rollout ? " rollout" : " voronoi"), taus_text});
    }
  }
  return {"planner-seeds", md};
}

GeneratedBlock planner_held_out(const PaperResults& p) {
  std::string md =
      row({"scenario", "voronoi median (range)", "rollout median (range)", "ratio"}) + rule(4, 3);
  for (const PlannerCase& c : kPlannerCases) {
    const Runs& a3 = runs_of(p, std::string(c.name) + " voronoi held-out");
    const Runs& ours = runs_of(p, std::string(c.name) + " rollout held-out");
    md += row({c.name, tau_cell(a3), tau_cell(ours),
               fixed(summarise(ours).median / summarise(a3).median, 2)});
  }
  return {"planner-held-out", md};
}

}  // namespace

const std::vector<std::string>& paper_block_ids() {
  static const std::vector<std::string> ids = {"fig6",
                                               "fig7",
                                               "fig8",
                                               "fig9",
                                               "fig10",
                                               "fig11",
                                               "fig12",
                                               "terrain-seeds",
                                               "terrain-summary",
                                               "dem-valley",
                                               "unknown-summary",
                                               "unknown-seeds",
                                               "unknown-z10",
                                               "unknown-uneven",
                                               "planner-summary",
                                               "planner-seeds",
                                               "planner-held-out"};
  return ids;
}

std::vector<GeneratedBlock> paper_blocks(const PaperResults& p) {
  std::vector<GeneratedBlock> blocks = {figure6(p),
                                        figure7(p),
                                        figure8(p),
                                        figure9(p),
                                        figure10(p),
                                        figure11(p),
                                        figure12(p),
                                        terrain_seeds(p),
                                        terrain_summary(p),
                                        elevation_file(p),
                                        unknown_summary(p),
                                        unknown_seeds(p),
                                        unknown_low_altitude(p),
                                        unknown_uneven(p),
                                        planner_summary(p),
                                        planner_seeds(p),
                                        planner_held_out(p)};
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (i >= paper_block_ids().size() || blocks[i].id != paper_block_ids()[i]) {
      throw std::logic_error("paper_block_ids() does not list block " + blocks[i].id);
    }
  }
  return blocks;
}

}  // namespace uavcov::tools
