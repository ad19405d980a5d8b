#pragma once
// The plots of one report folder, drawn after a run (`uavcov sim`, `uavcov run`) or on request
// (`uavcov report DIR`): snapshots.{png,svg} by tools/plot/uavcov_plot.py, then report.html
// rewritten from the typed report so that it shows them.
#include "mission_report.hpp"

#include <filesystem>
#include <string>

namespace uavcov::tools {

// Draws the plots into `folder` (which holds `report`'s files) and rewrites its report.html.
// Returns false when plotting failed, after saying why on stderr prefixed with `command`; the
// page is rewritten either way (it links only the plots that exist).
// @throws std::runtime_error when report.html cannot be written.
bool plot_report_folder(const std::filesystem::path& folder, const MissionReport& report,
                        const std::string& command);

}  // namespace uavcov::tools
