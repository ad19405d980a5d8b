#pragma once
// The reader of a report folder: turns the files report_files.hpp wrote back into the typed
// MissionReport, so that `uavcov report DIR` redraws the page and `uavcov run` prints the summary
// from the same struct `uavcov sim` has in memory. What it returns equals as_written() of the
// report that was written (report_reader_test.cpp checks that round trip).
#include "mission_report.hpp"

#include <filesystem>
#include <stdexcept>

namespace uavcov {

// A report folder that is missing, malformed or of another schema. The message names the file,
// the line (CSV) or key (JSON), what was expected and what was found.
class ReportReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ReportContent {
  summary,  // report.json only: every statistic, no per-visit, per-gap, per-loss or per-tick rows
  all,      // also visits.csv, gaps.csv, losses.csv and trajectories.csv
};

// @throws ReportReadError
MissionReport read_report_folder(const std::filesystem::path& folder,
                                 ReportContent content = ReportContent::all);

}  // namespace uavcov
