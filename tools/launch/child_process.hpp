#pragma once
// The launcher's side of process supervision: child processes with their output captured through
// pipes, and the launcher's own signals (SIGINT, SIGTERM, SIGCHLD) turned into a file descriptor,
// so that one poll() loop waits on children's output, children's exits and Ctrl-C together and
// nothing runs inside a signal handler.
#include <sys/types.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace uavcov::tools {

// How a child process ended.
struct ExitStatus {
  int code = 0;    // the exit code, when signal == 0
  int signal = 0;  // the signal that ended it, 0 when it exited
  bool ok() const { return signal == 0 && code == 0; }
  // "exit 1", "killed by signal 11 (Segmentation fault)"
  std::string describe() const;
};

// One child process. It runs in a process group of its own, so that a SIGKILL reaches anything
// it started, and gets SIGTERM if the launcher dies (PR_SET_PDEATHSIG), so that a killed launcher
// leaves no orphan on the bus. Its stdin is /dev/null; stdout and stderr are pipes read here.
// Not copyable: it owns the pipes and the pid.
class ChildProcess {
 public:
  enum class Stream { out = 0, err = 1 };

  // Starts `program` with `args` (argv[0] is the program's path).
  // @throws std::system_error when the pipes cannot be made, fork fails, or the program cannot
  // be executed: the exec error comes back through a close-on-exec pipe, so a missing program
  // is an error here rather than a child that exits 127.
  ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& args);
  // Closes the pipes. Neither signals nor waits: stopping a child is the owner's decision.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return !status_; }
  const std::optional<ExitStatus>& status() const { return status_; }

  // Sends `sig` to the child's process group (the child and whatever it started: `fastdds
  // discovery` is a script that runs the server as its own child, and left it running when only
  // the script was told to stop); nothing once the child has been reaped (its pid may be reused).
  void send(int sig);
  // SIGKILL to the child's whole process group; nothing once it has been reaped.
  void kill_group();
  // Collects the exit status without blocking. True when the process has just been reaped.
  bool reap();

  // The read end of a pipe, -1 once it is closed (end of file seen).
  int fd(Stream s) const { return fds_[static_cast<int>(s)]; }
  // Appends to `into` whatever can be read now without blocking; closes the pipe at end of file.
  void read_available(Stream s, std::string& into);

 private:
  pid_t pid_ = -1;
  int fds_[2] = {-1, -1};
  std::optional<ExitStatus> status_;
};

// The launcher's signals as a file descriptor (signalfd). While it exists, SIGINT, SIGTERM,
// SIGCHLD (and SIGHUP, unless it was ignored on entry, as under nohup) are blocked and readable
// from fd(); SIGPIPE is ignored, so that a closed stdout cannot kill the launcher while it still
// has children to stop. SIGINT and SIGTERM get their default disposition back first: a shell
// starts background jobs with SIGINT ignored, which would make `kill -INT` do nothing.
// ChildProcess undoes all of this in the child before exec.
class SignalChannel {
 public:
  SignalChannel();  // @throws std::system_error
  ~SignalChannel();
  SignalChannel(const SignalChannel&) = delete;
  SignalChannel& operator=(const SignalChannel&) = delete;

  int fd() const { return fd_; }
  // The signals that arrived since the last call, in order (SIGCHLD included).
  std::vector<int> take();

 private:
  int fd_ = -1;
  sigset_t previous_mask_{};
  struct sigaction previous_int_{}, previous_term_{}, previous_pipe_{}, previous_chld_{};
};

// The path of `name` in the folders of $PATH, if it is there and executable.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

}  // namespace uavcov::tools
