#pragma once
// Runs tools/plot/uavcov_plot.py (matplotlib). CMake copies it to <bin>/plot/ beside uavcov;
// UAVCOV_PLOT_SCRIPT overrides the path and UAVCOV_PYTHON the interpreter (default: Debian's
// /usr/bin/python3, which has python3-matplotlib, else python3 on the PATH).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/types.h>

namespace uavcov::tools {

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The script's path. @throws PlotError when it is not where it should be.
std::filesystem::path plot_script();

// A plot started before its input exists: the script loads matplotlib (a second of CPU, the
// larger part of drawing a figure) while the caller runs the missions, and reads no file until
// run() tells it to. Its output goes to this process's stderr.
class PlotScript {
 public:
  // Starts the script with `args`. A script that cannot start is reported by run(), so that the
  // missions still run and write their reports.
  explicit PlotScript(const std::vector<std::string>& args);
  PlotScript(const PlotScript&) = delete;
  PlotScript& operator=(const PlotScript&) = delete;
  // Not run: tells the script to exit without drawing, and waits for it.
  ~PlotScript();

  // Lets the script draw and waits for it. Call once.
  // @throws PlotError when it could not be started or does not exit 0.
  void run();

 private:
  void finish(const char* word);
  int wait_status();

  std::vector<std::string> argv_;
  std::string start_error_;
  pid_t pid_ = -1;
  int control_ = -1;  // our end of the script's stdin
};

// Starts the script with `args` and waits for it: PlotScript(args).run().
// @throws PlotError when it cannot be started or does not exit 0.
void run_plot_script(const std::vector<std::string>& args);

// The folder of the running uavcov executable.
std::filesystem::path executable_folder();

}  // namespace uavcov::tools
