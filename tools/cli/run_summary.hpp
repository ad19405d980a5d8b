#pragma once
// The summary `uavcov run` prints at the end. The launcher never sees a MissionReport (the
// monitor is another process), so it reads the monitor's report back (common/report
// report_reader.hpp) and prints it with the same summary_text as `uavcov sim`.
#include "launcher.hpp"

#include <filesystem>
#include <string>

namespace uavcov::tools {

// @throws std::runtime_error naming the file and key when it cannot be read, is not JSON, or is
// not a report of this uavcov's schema.
RunSummary report_summary(const std::filesystem::path& report_json);

}  // namespace uavcov::tools
