#pragma once
// Runs tools/plot/uavcov_plot.py (matplotlib), shipped as share/uavcov/plot/uavcov_plot.py
// (tools/resources); UAVCOV_PLOT_SCRIPT overrides the path and UAVCOV_PYTHON the interpreter
// (default: Debian's /usr/bin/python3, which has python3-matplotlib, else python3 on the PATH).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::tools {

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The script's path. @throws PlotError when it is not where it should be.
std::filesystem::path plot_script();

// Runs the script with `args`, its output going to this process's stderr.
// @throws PlotError when it cannot be started or does not exit 0.
void run_plot_script(const std::vector<std::string>& args);

}  // namespace uavcov::tools
