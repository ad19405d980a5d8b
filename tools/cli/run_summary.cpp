#include "run_summary.hpp"

#include "report_files.hpp"
#include "report_reader.hpp"

#include <cstdio>

namespace uavcov::tools {

RunSummary report_summary(const std::filesystem::path& report_json) {
  const MissionReport report = read_report_folder(report_json.parent_path(), ReportContent::summary);
  RunSummary summary{summary_text(report), report.end.complete, report.ticks_missed.size(), {}};
  for (const TeamChange& change : report.team_changes) {
    if (change.back) continue;
    char line[64];
    std::snprintf(line, sizeof line, "UAV %d (left at %.1f s)", static_cast<int>(change.uav),
                  change.left);
    summary.absent_at_end.emplace_back(line);
  }
  return summary;
}

}  // namespace uavcov::tools
