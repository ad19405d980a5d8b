#pragma once
// How the report folder writes its numbers: each kind of quantity to a fixed number of decimals,
// what the quantity means (docs/report.md lists them; docs/report.schema.json carries them as
// "x-decimals"). Every writer (report.json, the CSVs, report.md, report.html, the end-of-run
// summary) formats as_written(report), so a report read back from its folder is the report that
// was written, and prints the same.
#include "mission_report.hpp"

#include <string>

namespace uavcov {

inline constexpr const char* kReportSchema = "uavcov.report/2";

// Decimals per kind of number.
namespace report_decimals {
// report.json: times and durations of the mission (instants, gaps, tau, holding, searches): the
// shipped tick is 0.1 s, and no statistic of the run means more than that.
inline constexpr int kSeconds = 1;
inline constexpr int kTickLength = 3;  // dt_s
inline constexpr int kDistance = 1;    // distance flown, m
inline constexpr int kSeparation = 2;  // smallest separation, m: a safety margin, to the cm
inline constexpr int kGeometry = 2;    // camera altitude, region, m
inline constexpr int kAngle = 4;       // camera field of view, rad
inline constexpr int kRatio = 4;        // delivery ratio of a link
inline constexpr int kLinkSeconds = 3;  // outage and age of a link: whole ticks, of dt_s's decimals
inline constexpr int kCounterSeconds = 3;  // counters named *_s: data ages, s
// counters.wall_time_s: a shipped mission runs in process in a few ms, which whole ms would tell
// to within a tenth (bench/bench.py's in-process rate is ticks over this).
inline constexpr int kWallSeconds = 6;
// The CSVs, which keep every tick's instant and the recorded poses.
inline constexpr int kCsvTime = 3;       // s
inline constexpr int kCsvPosition = 4;   // m
inline constexpr int kCsvHeading = 5;    // rad
inline constexpr int kCsvSpeed = 4;      // m/s
}  // namespace report_decimals

// `value` with exactly `decimals` decimals, locale-independent.
std::string fixed(double value, int decimals);
// The same appended to `out` (no string of its own: for files of many numbers).
void append_fixed(std::string& out, double value, int decimals);

// The double that fixed(value, decimals) denotes: what a reader of the file gets back. Never
// negative zero.
double rounded(double value, int decimals);

// The report as its files say it: every number rounded to its kind's decimals. Idempotent.
MissionReport as_written(const MissionReport& report);
// as_written without the trajectory rows, which only trajectories.csv holds (rounding tens of
// thousands of rows would cost more than a short mission): what the summaries and pages use.
MissionReport as_written_summary(const MissionReport& report);

// Counters are seconds when their name ends in "_s" (kCounterSeconds decimals, wall_time_s
// kWallSeconds), otherwise counts (integers).
bool counter_is_seconds(const std::string& name);
// The decimals a counter is written with.
int counter_decimals(const std::string& name);

}  // namespace uavcov
