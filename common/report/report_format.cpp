#include "report_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace uavcov {

namespace d = report_decimals;

// std::to_chars prints what printf's "%.*f" prints (both exact, rounding half to even), about
// ten times faster, which matters for the trajectory file's million numbers.
void append_fixed(std::string& out, double value, int decimals) {
  char buffer[400];  // DBL_MAX has 309 digits before the point
  if (!std::isfinite(value) || decimals < 0 || decimals > 60) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    out += buffer;
    return;
  }
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

std::string fixed(double value, int decimals) {
  std::string text;
  append_fixed(text, value, decimals);
  return text;
}

double rounded(double value, int decimals) {
  // Through the text itself, so that parsing a written number gives exactly this double.
  const double r = std::strtod(fixed(value, decimals).c_str(), nullptr);
  return r == 0.0 ? 0.0 : r;
}

bool counter_is_seconds(const std::string& name) {
  return name.size() >= 2 && name.compare(name.size() - 2, 2, "_s") == 0;
}

namespace {

void round_in_place(double& value, int decimals) { value = rounded(value, decimals); }

void round_in_place(std::optional<double>& value, int decimals) {
  if (value) *value = rounded(*value, decimals);
}

void round_stats(TargetRevisitStats& s) {
  round_in_place(s.first_visit, d::kSeconds);
  round_in_place(s.max_gap, d::kSeconds);
  round_in_place(s.mean_gap, d::kSeconds);
  round_in_place(s.p95_gap, d::kSeconds);
}

}  // namespace

MissionReport as_written(const MissionReport& report) {
  MissionReport r = report;
  round_in_place(r.duration, d::kSeconds);
  round_in_place(r.dt, d::kTickLength);
  round_in_place(r.camera_altitude, d::kGeometry);
  round_in_place(r.camera_fov, d::kAngle);
  round_in_place(r.region_width, d::kGeometry);
  round_in_place(r.region_height, d::kGeometry);
  round_in_place(r.observed_from, d::kSeconds);
  round_in_place(r.observed_to, d::kSeconds);
  round_in_place(r.max_revisit, d::kSeconds);
  round_in_place(r.max_claimed_revisit, d::kSeconds);
  for (TargetReport& t : r.targets) {
    round_stats(t.truth);
    round_stats(t.claimed);
  }
  for (UavReport& u : r.uavs) {
    round_in_place(u.distance, d::kDistance);
    round_in_place(u.hold_time, d::kSeconds);
    round_in_place(u.idle_time, d::kSeconds);
    round_in_place(u.last_state_time, d::kSeconds);
  }
  round_in_place(r.min_separation, d::kSeparation);
  for (Visit& v : r.visits) {
    round_in_place(v.start, d::kCsvTime);
    round_in_place(v.end, d::kCsvTime);
  }
  for (Gap& g : r.gaps) {
    round_in_place(g.start, d::kCsvTime);
    round_in_place(g.end, d::kCsvTime);
  }
  LossSummary& l = r.loss_summary;
  round_in_place(l.median_search, d::kSeconds);
  round_in_place(l.max_search, d::kSeconds);
  round_in_place(l.total_search, d::kSeconds);
  for (TargetLoss& loss : r.losses) {
    round_in_place(loss.start, d::kCsvTime);
    round_in_place(loss.found, d::kCsvTime);
    round_in_place(loss.search_time, d::kCsvTime);
  }
  for (TrajectoryRow& t : r.trajectories) {
    round_in_place(t.time, d::kCsvTime);
    for (int k = 0; k < 3; ++k) t.position[k] = rounded(t.position[k], d::kCsvPosition);
    round_in_place(t.heading, d::kCsvHeading);
    round_in_place(t.speed, d::kCsvSpeed);
    if (!t.is_uav) {  // a target has no pursuit target or mode: its CSV fields are empty
      t.pursuit = 0;
      t.mode = UavMode::idle;
    }
  }
  for (auto& [name, value] : r.counters) {
    // A count is an integer; anything else is seconds.
    value = counter_is_seconds(name) ? rounded(value, d::kCounterSeconds) : rounded(value, 0);
  }
  return r;
}

MissionReport as_written_summary(const MissionReport& report) {
  MissionReport copy = report;
  copy.trajectories.clear();
  return as_written(copy);
}

}  // namespace uavcov
