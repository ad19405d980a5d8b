#include "run_summary.hpp"

#include "report_files.hpp"
#include "report_reader.hpp"

namespace uavcov::tools {

RunSummary report_summary(const std::filesystem::path& report_json) {
  const MissionReport report = read_report_folder(report_json.parent_path(), ReportContent::summary);
  return {summary_text(report), report.end.complete, report.ticks_missed.size()};
}

}  // namespace uavcov::tools
