#pragma once
// The summary `uavcov run` prints at the end. The launcher never sees a MissionReport (the
// monitor is another process), so it reads the monitor's report.json back and prints the same
// table as `uavcov sim` (common/report_files.cpp print_summary): per target visits, first visit,
// mean and max gap; tau; smallest separation.
#include <filesystem>
#include <string>

namespace uavcov::tools {

// @throws std::runtime_error naming the file when it cannot be read, is not JSON, or is not a
// uavcov.report/1 summary.
std::string report_summary(const std::filesystem::path& report_json);

}  // namespace uavcov::tools
