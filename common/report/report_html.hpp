#pragma once
// report.html: the page a person opens first. It is built from the files of a report folder
// (report.json, visits.csv, gaps.csv), so `uavcov sim`, the monitor and `uavcov report DIR`
// render the same page. It is self-contained: inline CSS, no script, no network resource;
// plots are linked relatively, and only when their files exist in the folder.
#include <filesystem>
#include <string>
#include <string_view>

namespace uavcov {

// Plots a report folder may hold (tools/plot/uavcov_plot.py writes them), without extension.
inline constexpr const char* kRunPlotName = "snapshots";

// Text safe inside HTML elements and attribute values.
std::string html_escape(std::string_view text);

// A complete page: the shared style sheet, `title`, and `body` (already HTML).
std::string html_page(std::string_view title, std::string_view body);

// The page for the report folder `folder`.
// @throws std::runtime_error when report.json is missing or unreadable.
std::string run_report_html(const std::filesystem::path& folder);

// Writes folder/report.html (through a temporary name, like the other report files).
// @throws std::runtime_error naming the file that could not be read or written.
void write_run_report_html(const std::filesystem::path& folder);

}  // namespace uavcov
