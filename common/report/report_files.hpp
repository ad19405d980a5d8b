#pragma once
// The writer of a run's report folder (docs/report.md documents it): report.json, visits.csv,
// gaps.csv, losses.csv, trajectories.csv, report.md and report.html; and the short summary
// printed at the end of a run. report_reader.hpp turns a folder back into a MissionReport.
// Every text is made from as_written(report) (report_format.hpp).
#include "mission_report.hpp"
#include "report_format.hpp"
#include "report_html.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace uavcov {

// The JSON summary as text (stable key order, so identical runs give identical files).
std::string report_json(const MissionReport& report);

std::string visits_csv(const MissionReport& report);
std::string gaps_csv(const MissionReport& report);
std::string losses_csv(const MissionReport& report);
std::string trajectories_csv(const MissionReport& report);
std::string report_markdown(const MissionReport& report);

// Writes every file of the folder (creating it), report.html included. Each file is written to
// a temporary name and renamed, so an interrupted write never leaves a half file under the real
// name; report.json comes last of the data files, so its presence means they are complete.
// @throws std::runtime_error naming the file that could not be written.
void write_report_folder(const std::filesystem::path& folder, const MissionReport& report);

// Writes folder/report.html for `report`, linking the plots and data files the folder holds.
// @throws std::runtime_error naming the file.
void write_run_report_html(const std::filesystem::path& folder, const MissionReport& report);
// Which of the page's plots and data files `folder` holds.
RunPageFiles run_page_files(const std::filesystem::path& folder);

// Writes `text` to `path` through a temporary name (as the folder's files are written).
// @throws std::runtime_error naming the file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// What `uavcov sim` and `uavcov run` print at the end: per target visits, first visit, mean and
// max gap; tau; smallest separation; losses with unknown paths; ticks the monitor missed.
void print_summary(std::ostream& out, const MissionReport& report);
std::string summary_text(const MissionReport& report);

}  // namespace uavcov
