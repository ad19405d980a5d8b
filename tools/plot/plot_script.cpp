#include "plot_script.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace uavcov::tools {

namespace fs = std::filesystem;

fs::path executable_folder() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : self.parent_path();
}

fs::path plot_script() {
  if (const char* p = std::getenv("UAVCOV_PLOT_SCRIPT"); p != nullptr && *p != '\0') return p;
  const fs::path script = executable_folder() / "plot" / "uavcov_plot.py";
  if (!fs::exists(script)) {
    throw PlotError("plot script " + script.string() +
                    " not found (the build copies tools/plot/uavcov_plot.py there; or set "
                    "UAVCOV_PLOT_SCRIPT)");
  }
  return script;
}

namespace {

std::string python_interpreter() {
  if (const char* p = std::getenv("UAVCOV_PYTHON"); p != nullptr && *p != '\0') return p;
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

}  // namespace

PlotScript::PlotScript(const std::vector<std::string>& args) {
  try {
    // --wait: the script imports, then waits for a word on its stdin before it reads anything.
    argv_ = {python_interpreter(), plot_script().string(), "--wait"};
  } catch (const PlotError& e) {
    start_error_ = e.what();
    return;
  }
  argv_.insert(argv_.end(), args.begin(), args.end());
  // A socket, not a pipe: writing to a script that already died is then an error (send with
  // MSG_NOSIGNAL), not a SIGPIPE that kills uavcov.
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
    start_error_ = std::string("socketpair: ") + std::strerror(errno);
    return;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, ends[1], STDIN_FILENO);  // dup2 clears CLOEXEC
  std::vector<char*> argv;
  for (std::string& a : argv_) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int err = posix_spawnp(&pid_, argv_[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(ends[1]);
  if (err != 0) {
    close(ends[0]);
    pid_ = -1;
    start_error_ = "cannot start " + argv_[0] + ": " + std::strerror(err);
    return;
  }
  control_ = ends[0];
}

PlotScript::~PlotScript() {
  if (pid_ <= 0) return;
  finish("stop\n");
  try {
    wait_status();
  } catch (const PlotError&) {
    // Nothing to report from a destructor: the plot was not wanted any more.
  }
}

void PlotScript::finish(const char* word) {
  if (control_ < 0) return;
  // Failure is fine here: a script that is gone reports itself through its exit status.
  (void)send(control_, word, std::strlen(word), MSG_NOSIGNAL);
  close(control_);
  control_ = -1;
}

int PlotScript::wait_status() {
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      pid_ = -1;
      throw PlotError(std::string("waitpid: ") + std::strerror(errno));
    }
  }
  pid_ = -1;
  return status;
}

void PlotScript::run() {
  if (!start_error_.empty()) throw PlotError(start_error_);
  if (pid_ <= 0) throw PlotError("the plot script was already run");
  finish("go\n");
  const int status = wait_status();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw PlotError("plotting failed (" + argv_[0] + " " + argv_[1] + " " +
                    (argv_.size() > 3 ? argv_[3] : std::string()) +
                    " ...); is python3-matplotlib installed?");
  }
}

void run_plot_script(const std::vector<std::string>& args) { PlotScript(args).run(); }

}  // namespace uavcov::tools
