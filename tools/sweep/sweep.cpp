#include "sweep.hpp"

#include "report_files.hpp"
#include "scenario_loader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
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

// Up to nine digits and nothing else: a count or an index typed on the command line.
bool whole_number(const std::string& digits, std::uint64_t* value) {
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  *value = std::stoull(digits);
  return true;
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

SeedRange parse_sweep_seeds(const std::string& text, std::uint64_t max_count) {
  const auto fail = [&](const std::string& why) {
    return SweepSyntaxError("--seeds " + text + ": " + why);
  };
  const auto number = whole_number;
  SeedRange seeds;
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    if (!number(text, &seeds.last)) throw fail("expected N (seeds 1..N) or FIRST:LAST, whole numbers");
  } else if (!number(text.substr(0, colon), &seeds.first) ||
             !number(text.substr(colon + 1), &seeds.last)) {
    throw fail("expected FIRST:LAST, two whole numbers (seeds FIRST..LAST)");
  }
  if (seeds.first < 1) throw fail("seeds start at 1");
  if (seeds.last < seeds.first) throw fail("LAST must not be below FIRST");
  if (seeds.count() > max_count) {
    throw fail("more than " + std::to_string(max_count) + " seeds");
  }
  return seeds;
}

void refuse_seed_override(const std::string& key) {
  if (key == "seed") {
    throw SweepSyntaxError("--set seed=...: the sweep sets each run's seed; give them with --seeds "
                           "N (1..N) or --seeds FIRST:LAST");
  }
}

std::vector<SweepPoint> sweep_points(const std::vector<SweepAxis>& axes, const SeedRange& seeds) {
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
    for (std::uint64_t s = seeds.first; s <= seeds.last; ++s) points.push_back({c, s});
  }
  return points;
}

SweepShard parse_sweep_shard(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    return SweepSyntaxError("--shard " + text + ": " + why);
  };
  const auto slash = text.find('/');
  const auto number = whole_number;
  SweepShard shard;
  if (slash == std::string::npos || !number(text.substr(0, slash), &shard.index) ||
      !number(text.substr(slash + 1), &shard.count)) {
    throw fail("expected I/N, two whole numbers (shard I of N)");
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw fail("I must be from 1 to N");
  }
  return shard;
}

SweepPlan plan_sweep(const std::string& scenario_file, const std::vector<std::string>& fixed_overrides,
                     const std::vector<SweepAxis>& axes, const SeedRange& seeds,
                     const std::filesystem::path& folders, const SweepShard& shard) {
  for (const std::string& o : fixed_overrides) refuse_seed_override(o.substr(0, o.find('=')));
  for (const SweepAxis& a : axes) refuse_seed_override(a.key);
  SweepPlan plan;
  const std::vector<SweepPoint> grid = sweep_points(axes, seeds);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!shard.holds(i + 1)) continue;
    const SweepPoint& point = grid[i];
    plan.points.push_back(point);
    plan.runs.push_back(i + 1);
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
    runs.push_back({plan.points[i], plan.runs[i], std::move(results[i])});
  }
  return runs;
}

std::vector<SweepRun> run_sweep(const std::string& scenario_file,
                                const std::vector<std::string>& fixed_overrides,
                                const std::vector<SweepAxis>& axes, const SeedRange& seeds,
                                unsigned threads, const BatchProgress& progress,
                                const std::filesystem::path& folders, const SweepShard& shard) {
  const SweepPlan plan = plan_sweep(scenario_file, fixed_overrides, axes, seeds, folders, shard);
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
         "pursuit_switches,min_separation_m,close_moments,error";
  for (const TargetId id : target_ids) out << ",tau_target_" << id << "_s";
  out << '\n';
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& run = runs[i];
    const MissionReport& r = run.result.report;
    out << run.run;
    for (const std::string& v : run.point.values) out << ',' << v;
    out << ',' << run.point.seed;
    if (!run.result.error.empty()) {
      std::string error = run.result.error;
      std::replace(error.begin(), error.end(), ',', ';');
      std::replace(error.begin(), error.end(), '\n', ' ');
      out << ",,,,,,,,,,," << error;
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
        << (r.min_separation ? fixed(*r.min_separation, 3) : std::string()) << ','
        << (r.close_moments ? std::to_string(*r.close_moments) : std::string()) << ',';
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
    // As the CSV has it (3 decimals), so that a merged sweep, which has only its CSV, prints
    // the same table.
    if (r.result.error.empty()) taus[r.point.values].push_back(std::stod(fixed(r.result.report.max_revisit, 3)));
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


// ---- sweep.json and the merge of shards ------------------------------------------------------

std::string file_digest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::uint64_t h = 0xcbf29ce484222325ULL;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h = (h ^ static_cast<unsigned char>(buffer[i])) * 0x100000001b3ULL;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kSweepSchema = "uavcov.sweep/1";

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

// A run number or seed of a CSV row. @throws SweepMergeError naming `where`.
std::uint64_t whole_number(const std::string& text, const std::string& what, const std::string& where) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw SweepMergeError(where + ": " + what + " '" + text + "' is not a whole number");
  }
  return std::stoull(text);
}

bool is_target_column(const std::string& name) { return name.rfind("tau_target_", 0) == 0; }

long target_of_column(const std::string& name, const std::string& source) {
  // "tau_target_<id>_s"
  const std::string id = name.substr(11, name.size() >= 13 ? name.size() - 13 : 0);
  if (id.empty() || name.size() < 13 || name.compare(name.size() - 2, 2, "_s") != 0 ||
      id.find_first_not_of("-0123456789") != std::string::npos) {
    throw SweepMergeError(source + ": column " + name + " is not tau_target_<id>_s");
  }
  return std::stol(id);
}

}  // namespace

std::string sweep_manifest_json(const SweepManifest& m) {
  Json axes = Json::array();
  for (const SweepAxis& a : m.axes) axes.push_back(Json{{"key", a.key}, {"values", a.values}});
  Json timings = Json::array();
  for (const SweepManifest::ShardTiming& t : m.timings) {
    timings.push_back(Json{{"shard", t.index},
                           {"runs", t.runs},
                           {"wall_s", t.wall_s},
                           {"threads", t.threads},
                           {"missions_per_s", t.missions_per_s},
                           {"host", t.host}});
  }
  Json j;
  j["schema"] = kSweepSchema;
  j["scenario"] = m.scenario;
  j["scenario_digest"] = m.scenario_digest;
  j["fixed"] = m.fixed_overrides;
  j["axes"] = axes;
  j["seeds"] = m.seeds.count();
  j["first_seed"] = m.seeds.first;
  j["grid_runs"] = m.grid_runs;
  j["shard"] = Json{{"index", m.shard.index}, {"count", m.shard.count}};
  j["timings"] = timings;
  return j.dump(2) + "\n";
}

SweepManifest parse_sweep_manifest(const std::string& json_text, const std::string& source) {
  SweepManifest m;
  const char* key = "";
  try {
    const Json j = Json::parse(json_text);
    key = "schema";
    if (j.at(key).get<std::string>() != kSweepSchema) {
      throw SweepMergeError(source + ": schema is " + j.at(key).dump() + ", expected \"" +
                            kSweepSchema + "\"");
    }
    key = "scenario";
    m.scenario = j.at(key).get<std::string>();
    key = "scenario_digest";
    m.scenario_digest = j.at(key).get<std::string>();
    key = "fixed";
    m.fixed_overrides = j.at(key).get<std::vector<std::string>>();
    key = "axes";
    for (const Json& a : j.at(key)) {
      m.axes.push_back({a.at("key").get<std::string>(), a.at("values").get<std::vector<std::string>>()});
    }
    key = "seeds";
    const auto count = j.at(key).get<std::uint64_t>();
    // Sweeps written before seed ranges ran seeds 1..N.
    key = "first_seed";
    m.seeds.first = j.contains(key) ? j.at(key).get<std::uint64_t>() : 1;
    if (count < 1 || m.seeds.first < 1) {
      throw SweepMergeError(source + ": seeds " + std::to_string(m.seeds.first) + " + " +
                            std::to_string(count) + " is not a range of seeds from 1");
    }
    m.seeds.last = m.seeds.first + count - 1;
    key = "grid_runs";
    m.grid_runs = j.at(key).get<std::size_t>();
    key = "shard";
    m.shard.index = j.at(key).at("index").get<std::uint64_t>();
    m.shard.count = j.at(key).at("count").get<std::uint64_t>();
    if (m.shard.count < 1 || m.shard.index < 1 || m.shard.index > m.shard.count) {
      throw SweepMergeError(source + ": shard " + std::to_string(m.shard.index) + "/" +
                            std::to_string(m.shard.count) + " is not I/N with 1 <= I <= N");
    }
    key = "timings";
    for (const Json& t : j.at(key)) {
      m.timings.push_back({t.at("shard").get<std::uint64_t>(), t.at("runs").get<std::size_t>(),
                           t.at("wall_s").get<double>(), t.at("threads").get<unsigned>(),
                           t.at("missions_per_s").get<double>(), t.at("host").get<std::string>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw SweepMergeError(source + (*key ? std::string(": key '") + key + "'" : std::string()) +
                          ": " + e.what());
  }
  return m;
}

SweepManifest merge_sweep_manifests(const std::vector<SweepManifest>& shards,
                                    const std::vector<std::string>& sources) {
  if (shards.empty()) throw SweepMergeError("no shard to merge");
  const SweepManifest& first = shards.front();
  const auto differs = [&](std::size_t i, const std::string& what) {
    return SweepMergeError(sources[i] + ": not a shard of the same sweep as " + sources.front() +
                           " (" + what + " differ)");
  };
  std::vector<std::string> holder(first.shard.count);
  SweepManifest merged = first;
  merged.shard = {};
  merged.timings.clear();
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const SweepManifest& m = shards[i];
    if (m.scenario_digest != first.scenario_digest) throw differs(i, "the scenario files");
    if (m.fixed_overrides != first.fixed_overrides) throw differs(i, "the fixed --set values");
    if (m.seeds != first.seeds) throw differs(i, "the seeds");
    if (m.axes.size() != first.axes.size()) throw differs(i, "the swept keys");
    for (std::size_t a = 0; a < m.axes.size(); ++a) {
      if (m.axes[a].key != first.axes[a].key || m.axes[a].values != first.axes[a].values) {
        throw differs(i, "the values of " + m.axes[a].key);
      }
    }
    if (m.shard.count != first.shard.count) throw differs(i, "the shard counts");
    std::string& who = holder[m.shard.index - 1];
    if (!who.empty()) {
      throw SweepMergeError("shard " + std::to_string(m.shard.index) + "/" +
                            std::to_string(m.shard.count) + " given twice: " + who + " and " +
                            sources[i]);
    }
    who = sources[i];
    merged.timings.insert(merged.timings.end(), m.timings.begin(), m.timings.end());
  }
  for (std::size_t k = 0; k < holder.size(); ++k) {
    if (holder[k].empty()) {
      throw SweepMergeError("shard " + std::to_string(k + 1) + "/" + std::to_string(first.shard.count) +
                            " is missing (give every shard's folder)");
    }
  }
  std::stable_sort(merged.timings.begin(), merged.timings.end(),
                   [](const auto& a, const auto& b) { return a.index < b.index; });
  return merged;
}

std::string merge_sweep_csvs(const std::vector<std::string>& csvs,
                             const std::vector<std::string>& sources, std::size_t grid_runs) {
  struct Row {
    std::string base;                        // the columns before the per-target ones, as written
    std::map<long, std::string> per_target;  // target id -> tau_j text
  };
  std::vector<std::string> base_header;
  std::string base_source;
  std::set<long> targets;
  std::vector<std::optional<Row>> rows(grid_runs);
  std::vector<std::string> row_source(grid_runs);
  for (std::size_t c = 0; c < csvs.size(); ++c) {
    const std::vector<std::string> lines = split_lines(csvs[c]);
    if (lines.empty()) throw SweepMergeError(sources[c] + ": empty, not a sweep CSV");
    const std::vector<std::string> header = split(lines.front(), ',');
    const auto first_target = std::find_if(header.begin(), header.end(), is_target_column);
    const std::vector<std::string> base(header.begin(), first_target);
    std::vector<long> columns;
    for (auto it = first_target; it != header.end(); ++it) {
      if (!is_target_column(*it)) throw SweepMergeError(sources[c] + ": column " + *it + " after the per-target ones");
      columns.push_back(target_of_column(*it, sources[c]));
      targets.insert(columns.back());
    }
    if (base.empty() || base.front() != "run") throw SweepMergeError(sources[c] + ": not a sweep CSV (no run column)");
    if (base_header.empty()) {
      base_header = base;
      base_source = sources[c];
    } else if (base != base_header) {
      throw SweepMergeError(sources[c] + ": its columns are not those of " + base_source);
    }
    for (std::size_t l = 1; l < lines.size(); ++l) {
      const std::vector<std::string> fields = split(lines[l], ',');
      const std::string where = sources[c] + ", line " + std::to_string(l + 1);
      if (fields.size() != header.size()) {
        throw SweepMergeError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                              std::to_string(header.size()));
      }
      const std::uint64_t run = whole_number(fields.front(), "run", where);
      if (run < 1 || run > grid_runs) {
        throw SweepMergeError(where + ": run " + fields.front() + " is not in the grid of " +
                              std::to_string(grid_runs) + " runs");
      }
      if (rows[run - 1]) {
        throw SweepMergeError(where + ": run " + fields.front() + " is also in " + row_source[run - 1]);
      }
      Row row;
      for (std::size_t f = 0; f < base.size(); ++f) row.base += (f ? "," : "") + fields[f];
      for (std::size_t k = 0; k < columns.size(); ++k) row.per_target[columns[k]] = fields[base.size() + k];
      rows[run - 1] = std::move(row);
      row_source[run - 1] = where;
    }
  }
  std::ostringstream out;
  for (std::size_t f = 0; f < base_header.size(); ++f) out << (f ? "," : "") << base_header[f];
  for (const long id : targets) out << ",tau_target_" << id << "_s";
  out << '\n';
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!rows[r]) {
      throw SweepMergeError("run " + std::to_string(r + 1) + " of " + std::to_string(grid_runs) +
                            " is in none of the shards' CSVs");
    }
    out << rows[r]->base;
    for (const long id : targets) {
      out << ',';
      if (const auto it = rows[r]->per_target.find(id); it != rows[r]->per_target.end()) out << it->second;
    }
    out << '\n';
  }
  return out.str();
}

std::vector<SweepRun> sweep_runs_from_csv(const std::string& csv, const std::vector<SweepAxis>& axes,
                                          const std::string& source) {
  const std::vector<std::string> lines = split_lines(csv);
  if (lines.empty()) throw SweepMergeError(source + ": empty, not a sweep CSV");
  const std::vector<std::string> header = split(lines.front(), ',');
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw SweepMergeError(source + ": no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  std::vector<std::size_t> axis_columns;
  for (const SweepAxis& a : axes) axis_columns.push_back(column(a.key));
  const std::size_t seed = column("seed"), tau = column("tau_s"), error = column("error");
  std::vector<SweepRun> runs;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string> fields = split(lines[l], ',');
    const std::string where = source + ", line " + std::to_string(l + 1);
    if (fields.size() != header.size()) {
      throw SweepMergeError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                            std::to_string(header.size()));
    }
    SweepRun run;
    for (const std::size_t c : axis_columns) run.point.values.push_back(fields[c]);
    run.point.seed = whole_number(fields[seed], "seed", where);
    run.run = whole_number(fields.front(), "run", where);
    run.result.error = fields[error];
    if (run.result.error.empty()) {
      double value = 0.0;
      if (!parse_double(fields[tau], &value)) {
        throw SweepMergeError(where + ": tau_s '" + fields[tau] + "' is not a number");
      }
      run.result.report.max_revisit = value;
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace uavcov::tools
