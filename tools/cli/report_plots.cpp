#include "report_plots.hpp"

#include "plot_script.hpp"
#include "report_files.hpp"

#include <iostream>

namespace uavcov::tools {

bool plot_report_folder(const std::filesystem::path& folder, const MissionReport& report,
                        const std::string& command) {
  bool drawn = true;
  try {
    run_plot_script({"run", folder.string()});
  } catch (const PlotError& e) {
    std::cerr << command << ": " << e.what() << " (--no-plots skips the plots)\n";
    drawn = false;
  }
  write_run_report_html(folder, report);
  return drawn;
}

}  // namespace uavcov::tools
