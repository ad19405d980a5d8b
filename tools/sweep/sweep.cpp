#include "sweep.hpp"

#include "report_files.hpp"
#include "scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <limits>
#include <set>
#include <sstream>

namespace uavcov::tools {

namespace {

bool parse_double(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(*value);
}

// Digits after the decimal point as typed ("0.25" -> 2), so generated values print as typed.
int decimals_of(const std::string& text) {
  const auto dot = text.find('.');
  if (dot == std::string::npos) return 0;
  const auto exponent = text.find_first_of("eE", dot);
  return static_cast<int>((exponent == std::string::npos ? text.size() : exponent) - dot - 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw SweepSyntaxError("--set " + argument + ": expected key=FIRST:LAST:STEP, key=a,b,c or key=value");
  }
  SweepAxis axis{argument.substr(0, eq), {}};
  const std::string spec = argument.substr(eq + 1);
  const auto fail = [&](const std::string& why) {
    return SweepSyntaxError("--set " + argument + ": " + why);
  };
  // A YAML list or map value ([3, 4], {kind: flat}) is one value, not a range or a list.
  if (!spec.empty() && (spec.front() == '[' || spec.front() == '{')) {
    axis.values.push_back(spec);
    return axis;
  }
  if (spec.find(':') != std::string::npos) {
    const auto parts = split(spec, ':');
    double first = 0, last = 0, step = 0;
    if (parts.size() != 3 || !parse_double(parts[0], &first) || !parse_double(parts[1], &last) ||
        !parse_double(parts[2], &step)) {
      throw fail("a range is FIRST:LAST:STEP, three numbers");
    }
    if (!(step > 0)) throw fail("the step must be positive");
    if (last < first) throw fail("LAST must not be below FIRST");
    const double count = std::floor((last - first) / step + 1e-9) + 1;
    if (count > 10000) throw fail("more than 10000 values");
    const int decimals = std::max({decimals_of(parts[0]), decimals_of(parts[1]), decimals_of(parts[2])});
    for (int i = 0; i < static_cast<int>(count); ++i) {
      // first + i * step, not accumulated, so the last value does not drift past LAST.
      axis.values.push_back(fixed(first + i * step, decimals));
    }
    return axis;
  }
  for (const std::string& v : split(spec, ',')) {
    if (v.empty()) throw fail("empty value in the list");
    axis.values.push_back(v);
  }
  if (axis.values.empty()) throw fail("no value");
  return axis;
}

std::vector<SweepPoint> sweep_points(const std::vector<SweepAxis>& axes, std::uint64_t seeds) {
  std::vector<std::vector<std::string>> combos{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos) {
      for (const std::string& v : axis.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    }
    combos = std::move(next);
  }
  std::vector<SweepPoint> points;
  for (const auto& c : combos) {
    for (std::uint64_t s = 1; s <= seeds; ++s) points.push_back({c, s});
  }
  return points;
}

SweepPlan plan_sweep(const std::string& scenario_file, const std::vector<std::string>& fixed_overrides,
                     const std::vector<SweepAxis>& axes, std::uint64_t seeds,
                     const std::filesystem::path& folders) {
  SweepPlan plan;
  plan.points = sweep_points(axes, seeds);
  plan.jobs.reserve(plan.points.size());
  for (const SweepPoint& point : plan.points) {
    std::vector<std::string> overrides = fixed_overrides;
    std::string name;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      overrides.push_back(axes[a].key + "=" + point.values[a]);
      name += axes[a].key + "-" + point.values[a] + "_";
    }
    overrides.push_back("seed=" + std::to_string(point.seed));
    name += "seed" + std::to_string(point.seed);
    plan.jobs.push_back({load_scenario_file(scenario_file, overrides),
                         folders.empty() ? std::filesystem::path() : folders / name});
  }
  return plan;
}

std::vector<SweepRun> sweep_runs(const SweepPlan& plan, std::vector<BatchResult> results) {
  std::vector<SweepRun> runs;
  runs.reserve(plan.points.size());
  for (std::size_t i = 0; i < plan.points.size() && i < results.size(); ++i) {
    runs.push_back({plan.points[i], std::move(results[i])});
  }
  return runs;
}

std::vector<SweepRun> run_sweep(const std::string& scenario_file,
                                const std::vector<std::string>& fixed_overrides,
                                const std::vector<SweepAxis>& axes, std::uint64_t seeds,
                                unsigned threads, const BatchProgress& progress,
                                const std::filesystem::path& folders) {
  const SweepPlan plan = plan_sweep(scenario_file, fixed_overrides, axes, seeds, folders);
  return sweep_runs(plan, run_batch(plan.jobs, threads, progress));
}

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRun>& runs) {
  // Per-target tau_j columns for every target id any run has, in id order.
  std::set<TargetId> target_ids;
  for (const SweepRun& r : runs) {
    for (const TargetReport& t : r.result.report.targets) target_ids.insert(t.truth.id);
  }
  std::ostringstream out;
  out << "run";
  for (const SweepAxis& a : axes) out << ',' << a.key;
  out << ",seed,tau_s,claimed_tau_s,mean_gap_s,visits,min_target_visits,distance_m,hold_s,"
         "pursuit_switches,min_separation_m,error";
  for (const TargetId id : target_ids) out << ",tau_target_" << id << "_s";
  out << '\n';
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& run = runs[i];
    const MissionReport& r = run.result.report;
    out << i + 1;
    for (const std::string& v : run.point.values) out << ',' << v;
    out << ',' << run.point.seed;
    if (!run.result.error.empty()) {
      std::string error = run.result.error;
      std::replace(error.begin(), error.end(), ',', ';');
      std::replace(error.begin(), error.end(), '\n', ' ');
      out << ",,,,,,,,,," << error;
      for (std::size_t k = 0; k < target_ids.size(); ++k) out << ',';
      out << '\n';
      continue;
    }
    double mean_gap = 0.0, distance = 0.0, hold = 0.0;
    int visits = 0, min_visits = std::numeric_limits<int>::max(), switches = 0;
    for (const TargetReport& t : r.targets) {
      mean_gap += t.truth.mean_gap / static_cast<double>(r.targets.size());
      visits += t.truth.visits;
      min_visits = std::min(min_visits, t.truth.visits);
    }
    for (const UavReport& u : r.uavs) {
      distance += u.distance;
      hold += u.hold_time;
      switches += u.pursuit_switches;
    }
    out << ',' << fixed(r.max_revisit, 3) << ',' << fixed(r.max_claimed_revisit, 3) << ','
        << fixed(mean_gap, 3) << ',' << visits << ',' << (r.targets.empty() ? 0 : min_visits) << ','
        << fixed(distance, 2) << ',' << fixed(hold, 2) << ',' << switches << ','
        << (r.min_separation ? fixed(*r.min_separation, 3) : std::string()) << ',';
    for (const TargetId id : target_ids) {
      out << ',';
      for (const TargetReport& t : r.targets) {
        if (t.truth.id == id) out << fixed(t.truth.max_gap, 3);
      }
    }
    out << '\n';
  }
  return out.str();
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0.0;
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void print_sweep_table(std::ostream& out, const std::vector<SweepAxis>& axes,
                       const std::vector<SweepRun>& runs) {
  std::map<std::vector<std::string>, std::vector<double>> taus;
  std::vector<std::vector<std::string>> order;
  for (const SweepRun& r : runs) {
    if (!taus.contains(r.point.values)) order.push_back(r.point.values);
    if (r.result.error.empty()) taus[r.point.values].push_back(r.result.report.max_revisit);
  }
  for (const SweepAxis& a : axes) out << "  " << a.key;
  out << "   runs  tau median  min     max (s)\n";
  for (const auto& values : order) {
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::size_t w = std::max(axes[a].key.size(), values[a].size());
      out << "  " << std::string(w - values[a].size(), ' ') << values[a];
    }
    const auto& t = taus[values];
    char line[96];
    std::snprintf(line, sizeof line, "   %4zu  %10.1f  %6.1f  %6.1f\n", t.size(), median(t),
                  t.empty() ? 0.0 : *std::min_element(t.begin(), t.end()),
                  t.empty() ? 0.0 : *std::max_element(t.begin(), t.end()));
    out << line;
  }
}


}  // namespace uavcov::tools
