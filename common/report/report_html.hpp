#pragma once
// report.html: the page a person opens first, built from the typed report (as_written, so a
// page made from a folder read back is the page that was written). It is self-contained: inline
// CSS, no script, no network resource; plots and data files are linked relatively, and only
// those the folder holds (report_files.hpp writes the page into the folder).
#include "mission_report.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace uavcov {

// Plots a report folder may hold (tools/plot/uavcov_plot.py writes them), without extension.
inline constexpr const char* kRunPlotName = "snapshots";

// Text safe inside HTML elements and attribute values.
std::string html_escape(std::string_view text);

// A complete page: the shared style sheet, `title`, and `body` (already HTML).
std::string html_page(std::string_view title, std::string_view body);

// What the folder beside the page holds, so that it links nothing that is missing.
struct RunPageFiles {
  bool snapshots_plot = false;          // snapshots.png (and .svg)
  std::vector<std::string> data_files;  // report.json, visits.csv, ... as present
};

// The page of one run.
std::string run_report_html(const MissionReport& report, const RunPageFiles& files);

}  // namespace uavcov
