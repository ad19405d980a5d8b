#pragma once
// The report folder of a run (docs/report.md documents it): report.json, visits.csv, gaps.csv,
// losses.csv, trajectories.csv and report.md; and the short summary table printed at the end of a run.
#include "mission_report.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace uavcov {

inline constexpr const char* kReportSchema = "uavcov.report/1";

// The JSON summary as text (stable key order, so identical runs give identical files).
// value with exactly `decimals` decimals, locale-independent (the report files' number format).
std::string fixed(double value, int decimals);
// The same appended to `out` (no string of its own: for files of many numbers).
void append_fixed(std::string& out, double value, int decimals);

std::string report_json(const MissionReport& report);

std::string visits_csv(const MissionReport& report);
std::string gaps_csv(const MissionReport& report);
std::string losses_csv(const MissionReport& report);
std::string trajectories_csv(const MissionReport& report);
std::string report_markdown(const MissionReport& report);

// Writes every file of the folder (creating it). Each file is written to a temporary name and
// renamed, so an interrupted write never leaves a half file under the real name.
// @throws std::runtime_error naming the file that could not be written.
void write_report_folder(const std::filesystem::path& folder, const MissionReport& report);

void print_summary(std::ostream& out, const MissionReport& report);

}  // namespace uavcov
