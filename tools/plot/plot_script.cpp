#include "plot_script.hpp"

#include "resources.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace uavcov::tools {

namespace fs = std::filesystem;

fs::path plot_script() {
  try {
    return shipped_path("plot/uavcov_plot.py", "UAVCOV_PLOT_SCRIPT");
  } catch (const ResourceError& e) {
    throw PlotError(std::string("plot script: ") + e.what());
  }
}

void run_plot_script(const std::vector<std::string>& args) {
  std::string python = "python3";
  if (const char* p = std::getenv("UAVCOV_PYTHON"); p != nullptr && *p != '\0') {
    python = p;
  } else if (access("/usr/bin/python3", X_OK) == 0) {
    python = "/usr/bin/python3";
  }
  std::vector<std::string> argv_text{python, plot_script().string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (err != 0) throw PlotError("cannot start " + python + ": " + std::strerror(err));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw PlotError(std::string("waitpid: ") + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw PlotError("plotting failed (" + python + " " + argv_text[1] + " " +
                    (args.empty() ? std::string() : args.front()) + " ...); is python3-matplotlib installed?");
  }
}

}  // namespace uavcov::tools
