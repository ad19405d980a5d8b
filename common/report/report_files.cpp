#include "report_files.hpp"

#include "report_html.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace uavcov {

namespace {

using Json = nlohmann::ordered_json;
namespace d = report_decimals;

Json optional_number(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json stats_json(const TargetRevisitStats& s) {
  return Json{{"id", s.id},
              {"visits", s.visits},
              {"first_visit_s", optional_number(s.first_visit)},
              {"max_gap_s", s.max_gap},
              {"mean_gap_s", s.mean_gap},
              {"p95_gap_s", s.p95_gap},
              {"gaps", s.gap_count}};
}

// Missed ticks as [first, last] runs: a monitor that lost a stretch says which, compactly.
Json tick_ranges(const std::vector<Tick>& ticks) {
  Json ranges = Json::array();
  for (std::size_t i = 0; i < ticks.size();) {
    std::size_t j = i;
    while (j + 1 < ticks.size() && ticks[j + 1] == ticks[j] + 1) ++j;
    ranges.push_back(Json::array({ticks[i], ticks[j]}));
    i = j + 1;
  }
  return ranges;
}

// The stretches of missed ticks in mission time ("t = 30.1-32.0 s, ..."), the first few: a
// restarted monitor's lost interval is one of them.
std::string missed_stretches(const MissionReport& r) {
  const Json ranges = tick_ranges(r.ticks_missed);
  constexpr std::size_t kShown = 3;
  std::string text;
  for (std::size_t i = 0; i < ranges.size() && i < kShown; ++i) {
    text += (i == 0 ? "t = " : ", ") + fixed(ranges[i][0].get<double>() * r.dt, 1) + "-" +
            fixed((ranges[i][1].get<double>() + 1) * r.dt, 1) + " s";
  }
  if (ranges.size() > kShown) text += " and " + std::to_string(ranges.size() - kShown) + " more";
  return text;
}

std::string end_text(const MissionEnd& end) {
  if (end.complete) return "flown to its last tick";
  if (end.by == "world_stopped") return "**cut short: the world stopped before the last tick**";
  if (end.by == "monitor_stopped") return "**cut short: the monitor stopped before the world's end**";
  return "**cut short (" + end.by + ")**";
}

std::string join_ids(const std::vector<UavId>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i) s += ';';
    s += std::to_string(ids[i]);
  }
  return s;
}

}  // namespace

std::string report_json(const MissionReport& report) {
  const MissionReport r = as_written_summary(report);
  Json j;
  j["schema"] = kReportSchema;
  j["scenario"] = r.scenario;
  j["algorithm"] = r.algorithm;
  j["seed"] = r.seed;
  j["runner"] = r.runner;
  j["duration_s"] = r.duration;
  j["dt_s"] = r.dt;
  // What the plots need to draw the footprints and the region (tools/plot/uavcov_plot.py).
  j["camera"] = Json{{"altitude_m", r.camera_altitude}, {"fov_rad", r.camera_fov}};
  j["region"] = Json{{"width_m", r.region_width}, {"height_m", r.region_height}};
  j["observed_from_s"] = r.observed_from;
  j["observed_to_s"] = r.observed_to;
  j["ticks_recorded"] = r.ticks_recorded;
  j["ticks_missed"] = r.ticks_missed.size();
  j["missed_tick_ranges"] = tick_ranges(r.ticks_missed);
  j["max_revisit_s"] = r.max_revisit;
  j["max_claimed_revisit_s"] = r.max_claimed_revisit;
  j["occluded_moments"] = r.occluded_moments;
  Json targets = Json::array();
  for (const TargetReport& t : r.targets) {
    Json tj = stats_json(t.truth);
    tj["occluded_ticks"] = t.occluded_ticks;
    tj["claimed"] = stats_json(t.claimed);
    targets.push_back(tj);
  }
  j["targets"] = targets;
  Json uavs = Json::array();
  for (const UavReport& u : r.uavs) {
    uavs.push_back(Json{{"id", u.id},
                        {"distance_m", u.distance},
                        {"hold_s", u.hold_time},
                        {"idle_s", u.idle_time},
                        {"pursuit_switches", u.pursuit_switches},
                        {"states", u.states},
                        {"last_state_s", optional_number(u.last_state_time)}});
  }
  j["uavs"] = uavs;
  j["min_separation_m"] = optional_number(r.min_separation);
  j["close_moments"] = r.close_moments ? Json(*r.close_moments) : Json(nullptr);
  const LossSummary& l = r.loss_summary;
  j["search"] = Json{{"paths_known", r.paths_known},
                     {"losses", l.losses},
                     {"found_again", l.found},
                     {"never_found", l.never_found},
                     {"median_search_s", l.median_search},
                     {"max_search_s", l.max_search},
                     {"total_search_s", l.total_search}};
  Json topics = Json::object();
  for (const auto& [name, a] : r.topics) {
    topics[name] = Json{{"expected", a.expected},
                        {"received", a.received},
                        {"dropped_malformed", a.dropped_malformed}};
  }
  j["topics"] = topics;
  Json links = Json::array();
  for (const LinkReport& link : r.links) {
    links.push_back(Json{{"from", link.from},
                         {"to", link.to},
                         {"sent", link.sent},
                         {"received", link.received},
                         {"delivery_ratio", link.delivery_ratio},
                         {"longest_outage_s", link.longest_outage},
                         {"median_age_s", link.median_age},
                         {"ticks", link.ticks}});
  }
  j["links"] = links;
  Json counters = Json::object();
  for (const auto& [name, value] : r.counters) {
    if (counter_is_seconds(name)) {
      counters[name] = value;
    } else {
      counters[name] = static_cast<std::int64_t>(value);
    }
  }
  j["counters"] = counters;
  j["end"] = Json{{"complete", r.end.complete}, {"by", r.end.by}};
  Json changes = Json::array();
  for (const TeamChange& c : r.team_changes) {
    changes.push_back(Json{{"uav", c.uav}, {"left_s", c.left}, {"back_s", optional_number(c.back)}});
  }
  j["team_changes"] = changes;
  const auto by_receiver = [](const std::map<std::string, ReasonCounts>& all) {
    Json out = Json::object();
    for (const auto& [receiver, counts] : all) {
      Json c = Json::object();
      for (const auto& [why, n] : counts) c[why] = n;
      out[receiver] = c;
    }
    return out;
  };
  j["dropped"] = by_receiver(r.dropped);
  j["faults"] = by_receiver(r.faults);
  return j.dump(2) + "\n";
}

std::string visits_csv(const MissionReport& report) {
  const MissionReport r = as_written_summary(report);
  std::ostringstream out;
  out << "target_id,start_s,end_s,uav_ids\n";
  for (const Visit& v : r.visits) {
    out << v.target << ',' << fixed(v.start, d::kCsvTime) << ',' << fixed(v.end, d::kCsvTime)
        << ',' << join_ids(v.uavs) << '\n';
  }
  return out.str();
}

std::string gaps_csv(const MissionReport& report) {
  const MissionReport r = as_written_summary(report);
  std::ostringstream out;
  out << "target_id,start_s,end_s,length_s,kind\n";
  for (const Gap& g : r.gaps) {
    out << g.target << ',' << fixed(g.start, d::kCsvTime) << ',' << fixed(g.end, d::kCsvTime)
        << ',' << fixed(g.length(), d::kCsvTime) << ',' << to_string(g.kind) << '\n';
  }
  return out.str();
}

std::string losses_csv(const MissionReport& report) {
  const MissionReport r = as_written_summary(report);
  std::ostringstream out;
  out << "target_id,searcher_uav,lost_s,found_s,found_by_uav,search_s\n";
  for (const TargetLoss& l : r.losses) {
    out << l.target << ',' << l.searcher << ',' << fixed(l.start, d::kCsvTime) << ','
        << (l.found ? fixed(*l.found, d::kCsvTime) : std::string()) << ','
        << (l.found ? std::to_string(l.found_by) : std::string()) << ','
        << fixed(l.search_time, d::kCsvTime) << '\n';
  }
  return out.str();
}

// Straight from the report: fixed(x, d) prints what rounded(x, d) holds, and rounding every row
// first would cost more than a short mission.
std::string trajectories_csv(const MissionReport& r) {
  std::string out = "time_s,entity,id,x_m,y_m,z_m,heading_rad,speed_mps,pursuit_target,mode\n";
  out.reserve(out.size() + 64 * r.trajectories.size());
  const auto field = [&out](double value, int decimals) {
    append_fixed(out, value, decimals);
    out += ',';
  };
  for (const TrajectoryRow& t : r.trajectories) {
    field(t.time, d::kCsvTime);
    out += t.is_uav ? "uav," : "target,";
    out += std::to_string(t.id);
    out += ',';
    field(t.position.x(), d::kCsvPosition);
    field(t.position.y(), d::kCsvPosition);
    field(t.position.z(), d::kCsvPosition);
    field(t.heading, d::kCsvHeading);
    field(t.speed, d::kCsvSpeed);
    if (t.is_uav) {
      out += std::to_string(t.pursuit);
      out += ',';
      out += to_string(t.mode);
    } else {
      out += ',';
    }
    out += '\n';
  }
  return out;
}

std::string report_markdown(const MissionReport& report) {
  const MissionReport r = as_written_summary(report);
  std::ostringstream out;
  out << "# uavcov report: " << r.scenario << "\n\n";
  out << "| | |\n|---|---|\n";
  out << "| algorithm | " << r.algorithm << " |\n";
  out << "| seed | " << r.seed << " |\n";
  out << "| runner | " << r.runner << " |\n";
  out << "| period observed | " << fixed(r.observed_from, 1) << " s to " << fixed(r.observed_to, 1)
      << " s |\n";
  out << "| ticks recorded / missed | " << r.ticks_recorded << " / " << r.ticks_missed.size()
      << (r.ticks_missed.empty() ? "" : " (" + missed_stretches(r) + ")") << " |\n";
  if (const auto it = r.counters.find("monitor_restarts"); it != r.counters.end()) {
    out << "| **monitor restarted** | **" << fixed(it->second, 0)
        << " time(s): the report merges the checkpoint; what it lost is among the missed ticks** |\n";
  }
  out << "| end | " << end_text(r.end) << " |\n";
  out << "| **max revisit time tau** | **" << fixed(r.max_revisit, 1) << " s** |\n";
  out << "| tau the UAVs claim | " << fixed(r.max_claimed_revisit, 1) << " s |\n";
  out << "| moments hidden by the terrain (tick, target) | " << r.occluded_moments << " |\n";
  out << "| smallest separation | "
      << (r.min_separation ? fixed(*r.min_separation, 2) + " m" : std::string("n/a")) << " |\n";
  out << "| ticks with a pair of UAVs closer than d_safe | "
      << (r.close_moments ? std::to_string(*r.close_moments) : std::string("not counted")) << " |\n";
  if (!r.paths_known) {
    const LossSummary& l = r.loss_summary;
    out << "| targets lost / found again / never found | " << l.losses << " / " << l.found << " / "
        << l.never_found << " |\n";
    out << "| search time median / max | " << fixed(l.median_search, 1) << " s / "
        << fixed(l.max_search, 1) << " s |\n";
  }
  out << "\n";
  out << "## Targets (ground truth)\n\n";
  out << "| target | visits | first visit (s) | mean gap (s) | p95 gap (s) | max gap (s) | occluded ticks | claimed visits |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const TargetReport& t : r.targets) {
    out << "| " << t.truth.id << " | " << t.truth.visits << " | "
        << (t.truth.first_visit ? fixed(*t.truth.first_visit, 1) : std::string("never")) << " | "
        << fixed(t.truth.mean_gap, 1) << " | " << fixed(t.truth.p95_gap, 1) << " | "
        << fixed(t.truth.max_gap, 1) << " | " << t.occluded_ticks << " | " << t.claimed.visits
        << " |\n";
  }
  out << "\n## UAVs\n\n| UAV | distance (m) | holding (s) | idle (s) | pursuit switches |\n";
  out << "|---:|---:|---:|---:|---:|\n";
  for (const UavReport& u : r.uavs) {
    out << "| " << u.id << " | " << fixed(u.distance, 1) << " | " << fixed(u.hold_time, 1) << " | "
        << fixed(u.idle_time, 1) << " | " << u.pursuit_switches << " |\n";
  }
  if (!r.topics.empty()) {
    out << "\n## Bus accounting\n\n| topic | expected | received | malformed dropped |\n";
    out << "|---|---:|---:|---:|\n";
    for (const auto& [name, a] : r.topics) {
      out << "| " << name << " | " << a.expected << " | " << a.received << " | "
          << a.dropped_malformed << " |\n";
    }
  }
  if (!r.links.empty()) {
    out << "\n## Links\n\nWhat each UAV received of each teammate's states (after the network and the "
           "scenario's link model).\n\n| from | to | sent | received | delivery | longest outage (s) "
           "| median age (s) |\n|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const LinkReport& link : r.links) {
      out << "| " << link.from << " | " << link.to << " | " << link.sent << " | " << link.received << " | "
          << fixed(link.delivery_ratio, d::kRatio) << " | " << fixed(link.longest_outage, d::kLinkSeconds)
          << " | " << fixed(link.median_age, d::kLinkSeconds) << " |\n";
    }
  }
  if (!r.team_changes.empty()) {
    out << "\n## UAVs that left the team\n\n| UAV | left (s) | back (s) |\n|---:|---:|---:|\n";
    for (const TeamChange& c : r.team_changes) {
      out << "| " << c.uav << " | " << fixed(c.left, 1) << " | "
          << (c.back ? fixed(*c.back, 1) : std::string("never")) << " |\n";
    }
  }
  const auto counts_table = [&out](const char* title, const char* what,
                                   const std::map<std::string, ReasonCounts>& all) {
    if (all.empty()) return;
    out << "\n## " << title << "\n\n| receiver | " << what << " | samples |\n|---|---|---:|\n";
    for (const auto& [receiver, counts] : all) {
      for (const auto& [why, n] : counts) out << "| " << receiver << " | " << why << " | " << n << " |\n";
    }
  };
  counts_table("Samples dropped (malformed or implausible)", "reason", r.dropped);
  counts_table("Faults", "fault", r.faults);
  if (!r.counters.empty()) {
    out << "\n## Counters\n\n| counter | value |\n|---|---:|\n";
    for (const auto& [name, value] : r.counters) {
      out << "| " << name << " | "
          << fixed(value, counter_decimals(name)) << " |\n";
    }
  }
  return out.str();
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temporary.string() + ": " + ec.message());
}

void write_report_folder(const std::filesystem::path& folder, const MissionReport& report) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error("cannot create " + folder.string() + ": " + ec.message());
  const MissionReport r = as_written_summary(report);
  write_file_atomically(folder / "visits.csv", visits_csv(r));
  write_file_atomically(folder / "gaps.csv", gaps_csv(r));
  write_file_atomically(folder / "losses.csv", losses_csv(r));
  write_file_atomically(folder / "trajectories.csv", trajectories_csv(report));
  write_file_atomically(folder / "report.md", report_markdown(r));
  write_file_atomically(folder / "report.json", report_json(r));
  write_run_report_html(folder, r);
}

RunPageFiles run_page_files(const std::filesystem::path& folder) {
  RunPageFiles files;
  files.snapshots_plot = std::filesystem::exists(folder / (std::string(kRunPlotName) + ".png"));
  for (const char* f :
       {"report.json", "report.md", "visits.csv", "gaps.csv", "losses.csv", "trajectories.csv"}) {
    if (std::filesystem::exists(folder / f)) files.data_files.emplace_back(f);
  }
  return files;
}

void write_run_report_html(const std::filesystem::path& folder, const MissionReport& report) {
  write_file_atomically(folder / "report.html", run_report_html(report, run_page_files(folder)));
}

std::string summary_text(const MissionReport& report) {
  const MissionReport r = as_written_summary(report);
  std::ostringstream out;
  out << r.scenario << " (" << r.algorithm << ", seed " << r.seed << ", " << r.runner << ", "
      << fixed(r.observed_from, 0) << "-" << fixed(r.observed_to, 0) << " s)\n";
  out << "  target  visits  first(s)  mean gap(s)  max gap(s)\n";
  for (const TargetReport& t : r.targets) {
    char line[128];
    std::snprintf(line, sizeof line, "  %6d  %6d  %8s  %11.1f  %10.1f\n", t.truth.id, t.truth.visits,
                  t.truth.first_visit ? fixed(*t.truth.first_visit, 1).c_str() : "never",
                  t.truth.mean_gap, t.truth.max_gap);
    out << line;
  }
  out << "  max revisit time tau = " << fixed(r.max_revisit, 1) << " s";
  if (r.min_separation) {
    out << ", smallest separation " << fixed(*r.min_separation, 2) << " m";
    if (r.close_moments.value_or(0) > 0) {
      out << " (closer than d_safe at " << *r.close_moments << " ticks)";
    }
  }
  out << '\n';
  if (!r.paths_known) {
    const LossSummary& l = r.loss_summary;
    out << "  targets lost " << l.losses << ", found again " << l.found << ", never found "
        << l.never_found << "; search time median " << fixed(l.median_search, 1) << " s, max "
        << fixed(l.max_search, 1) << " s\n";
  }
  // The distributed monitor can miss ticks (the in-process runner cannot); say so beside tau.
  if (!r.ticks_missed.empty()) {
    out << "  the monitor missed " << r.ticks_missed.size() << " ticks of the world's clock ("
        << missed_stretches(r) << ")\n";
  }
  if (const auto it = r.counters.find("monitor_restarts"); it != r.counters.end()) {
    out << "  the monitor was restarted " << fixed(it->second, 0)
        << " time(s); its report merges what the earlier ones wrote\n";
  }
  // Only what went wrong is told: a mission flown to its end by the whole team adds nothing.
  for (const TeamChange& c : r.team_changes) {
    out << "  UAV " << c.uav << " left the team at " << fixed(c.left, 1) << " s";
    if (c.back) {
      out << ", back at " << fixed(*c.back, 1) << " s\n";
    } else {
      out << " and never came back\n";
    }
  }
  if (!r.end.complete) {
    out << "  the mission was cut short before its last tick (" << r.end.by << ")\n";
  }
  return out.str();
}

void print_summary(std::ostream& out, const MissionReport& report) { out << summary_text(report); }

}  // namespace uavcov
