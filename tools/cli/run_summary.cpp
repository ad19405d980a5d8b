#include "run_summary.hpp"

#include "report_files.hpp"
#include "report_reader.hpp"

namespace uavcov::tools {

std::string report_summary(const std::filesystem::path& report_json) {
  return summary_text(read_report_folder(report_json.parent_path(), ReportContent::summary));
}

}  // namespace uavcov::tools
