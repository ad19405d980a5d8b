#include "report_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace uavcov {

namespace d = report_decimals;

namespace {

// 10^k for k <= 9: exact doubles, and the divisors of the fixed-point digits.
constexpr std::array<std::uint64_t, 10> kPowersOfTen = {
    1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};

// The common case of the report's numbers (a few decimals, |value| * 10^decimals below 2^40) in
// integer arithmetic: the product value * 10^decimals is y + error exactly (the fma gives the
// rounding error of a product exactly, 10^decimals being exact), so its nearest integer, half to
// even, is the digits printf and std::to_chars print, at a tenth of to_chars' cost. False when
// the value is outside that range (to_chars prints it).
bool append_fixed_small(std::string& out, double value, int decimals) {
  if (decimals > 9) return false;
  const double magnitude = std::fabs(value);
  const auto scale = static_cast<double>(kPowersOfTen[static_cast<std::size_t>(decimals)]);
  // Below 2^40 a product's rounding error is under 2^-13, so only a fraction near 0.5 can be
  // turned by it; above 1e-200 the error is never subnormal (so exact).
  const double y = magnitude * scale;
  if (!(y < 0x1p40) || (magnitude != 0.0 && magnitude < 1e-200)) return false;
  const double error = std::fma(magnitude, scale, -y);
  const double whole = std::floor(y);
  // The exact fraction is (y - whole) + error, y - whole being exact; its sign against one half
  // is that of the rounded sum, (y - whole) - 0.5 being exact whenever it is near zero.
  const double above_half = ((y - whole) - 0.5) + error;
  auto digits = static_cast<std::uint64_t>(whole);
  if (above_half > 0.0 || (above_half == 0.0 && digits % 2 == 1)) ++digits;
  // From the last digit back: the fraction's digits (its leading zeros kept), the point, the
  // integer part, the sign.
  char buffer[32];
  char* const end = buffer + sizeof buffer;
  char* p = end;
  const std::uint64_t divisor = kPowersOfTen[static_cast<std::size_t>(decimals)];
  std::uint64_t integral = digits / divisor;
  std::uint64_t fraction = digits % divisor;
  for (int i = 0; i < decimals; ++i) {
    *--p = static_cast<char>('0' + fraction % 10);
    fraction /= 10;
  }
  if (decimals > 0) *--p = '.';
  do {
    *--p = static_cast<char>('0' + integral % 10);
    integral /= 10;
  } while (integral != 0);
  if (std::signbit(value)) *--p = '-';  // as printf: "-0.000" for a negative that rounds to 0
  out.append(p, end);
  return true;
}

}  // namespace

// What printf's "%.*f" prints (exact, rounding half to even): the small case in integers, the
// rest by std::to_chars (also exact, about ten times faster than printf), which matters for the
// trajectory file's million numbers.
void append_fixed(std::string& out, double value, int decimals) {
  char buffer[400];  // DBL_MAX has 309 digits before the point
  if (!std::isfinite(value) || decimals < 0 || decimals > 60) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    out += buffer;
    return;
  }
  if (append_fixed_small(out, value, decimals)) return;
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

int counter_decimals(const std::string& name) {
  if (name == "wall_time_s") return d::kWallSeconds;
  return counter_is_seconds(name) ? d::kCounterSeconds : 0;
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
  for (LinkReport& link : r.links) {
    round_in_place(link.delivery_ratio, d::kRatio);
    round_in_place(link.longest_outage, d::kLinkSeconds);
    round_in_place(link.median_age, d::kLinkSeconds);
  }
  for (TeamChange& c : r.team_changes) {
    round_in_place(c.left, d::kSeconds);
    round_in_place(c.back, d::kSeconds);
  }
  for (auto& [name, value] : r.counters) {
    // A count is an integer; anything else is seconds.
    value = rounded(value, counter_decimals(name));
  }
  return r;
}

MissionReport as_written_summary(const MissionReport& report) {
  MissionReport copy = report;
  copy.trajectories.clear();
  return as_written(copy);
}

}  // namespace uavcov
