#include "child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace uavcov::tools {

namespace {

std::system_error os_error(const std::string& what, int error = errno) {
  return std::system_error(error, std::generic_category(), what);
}

// A pipe whose ends are closed on exec, so that no child inherits another child's pipes.
struct Pipe {
  int read = -1;
  int write = -1;
  Pipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw os_error("pipe");
    read = fds[0];
    write = fds[1];
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  int release_read() {
    const int fd = read;
    read = -1;
    return fd;
  }
  void close_read() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

}  // namespace

std::string ExitStatus::describe() const {
  if (signal == 0) return "exit " + std::to_string(code);
  return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

ChildProcess::ChildProcess(const std::filesystem::path& program,
                           const std::vector<std::string>& args) {
  // Everything the child needs is built before fork: between fork and exec only
  // async-signal-safe calls are allowed.
  std::vector<std::string> words;
  words.push_back(program.string());
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  Pipe out;
  Pipe err;
  Pipe exec_error;
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null_fd < 0) throw os_error("/dev/null");
  const pid_t parent = ::getpid();
  sigset_t empty;
  sigemptyset(&empty);
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);

  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(null_fd);
    throw os_error("fork", error);
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the launcher died before prctl took effect
    // Undo the launcher's signal set-up: the children take SIGINT/SIGTERM themselves.
    for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD}) ::sigaction(sig, &default_action, nullptr);
    ::sigprocmask(SIG_SETMASK, &empty, nullptr);
    if (::dup2(null_fd, STDIN_FILENO) < 0 || ::dup2(out.write, STDOUT_FILENO) < 0 ||
        ::dup2(err.write, STDERR_FILENO) < 0) {
      const int error = errno;
      [[maybe_unused]] const ssize_t n = ::write(exec_error.write, &error, sizeof error);
      ::_exit(127);
    }
    ::execv(argv[0], argv.data());
    const int error = errno;
    [[maybe_unused]] const ssize_t n = ::write(exec_error.write, &error, sizeof error);
    ::_exit(127);
  }

  // Also set here: whichever of parent and child runs first, the group exists before anyone
  // signals it. EACCES after the child's exec is expected and harmless.
  ::setpgid(pid, pid);
  ::close(null_fd);
  out.close_write();
  err.close_write();
  exec_error.close_write();
  int exec_errno = 0;
  ssize_t got = 0;
  do {
    got = ::read(exec_error.read, &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    int ignored = 0;
    ::waitpid(pid, &ignored, 0);
    throw os_error("cannot start " + program.string(), exec_errno);
  }
  pid_ = pid;
  fds_[0] = out.release_read();
  fds_[1] = err.release_read();
  for (int fd : fds_) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() {
  for (int& fd : fds_) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
}

void ChildProcess::send(int sig) {
  if (running()) ::kill(-pid_, sig);
}

void ChildProcess::kill_group() {
  if (running()) ::kill(-pid_, SIGKILL);
}

bool ChildProcess::reap() {
  if (!running()) return false;
  int raw = 0;
  const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
  if (r == 0) return false;
  if (r < 0) {
    if (errno == EINTR) return false;
    // ECHILD: somebody else reaped it; all that is known is that it is gone.
    status_ = ExitStatus{1, 0};
    return true;
  }
  if (WIFEXITED(raw)) {
    status_ = ExitStatus{WEXITSTATUS(raw), 0};
  } else if (WIFSIGNALED(raw)) {
    status_ = ExitStatus{0, WTERMSIG(raw)};
  } else {
    return false;  // stopped or continued: still alive
  }
  return true;
}

void ChildProcess::read_available(Stream s, std::string& into) {
  int& fd = fds_[static_cast<int>(s)];
  char buffer[65536];
  while (fd >= 0) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      into.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    ::close(fd);  // end of file, or an error that will not go away
    fd = -1;
  }
}

SignalChannel::SignalChannel() {
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  struct sigaction ignore_action = default_action;
  ignore_action.sa_handler = SIG_IGN;
  ::sigaction(SIGINT, &default_action, &previous_int_);
  ::sigaction(SIGTERM, &default_action, &previous_term_);
  // SIGCHLD ignored would make the kernel reap children before we can read their status.
  ::sigaction(SIGCHLD, &default_action, &previous_chld_);
  ::sigaction(SIGPIPE, &ignore_action, &previous_pipe_);

  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCHLD);
  struct sigaction hup {};
  ::sigaction(SIGHUP, nullptr, &hup);
  if (hup.sa_handler != SIG_IGN) sigaddset(&set, SIGHUP);
  ::sigprocmask(SIG_BLOCK, &set, &previous_mask_);
  fd_ = ::signalfd(-1, &set, SFD_CLOEXEC | SFD_NONBLOCK);
  if (fd_ < 0) {
    const int error = errno;
    ::sigprocmask(SIG_SETMASK, &previous_mask_, nullptr);
    throw os_error("signalfd", error);
  }
}

SignalChannel::~SignalChannel() {
  ::close(fd_);
  // Dispositions before the mask: a signal still pending meets the caller's own handling.
  ::sigaction(SIGINT, &previous_int_, nullptr);
  ::sigaction(SIGTERM, &previous_term_, nullptr);
  ::sigaction(SIGCHLD, &previous_chld_, nullptr);
  ::sigaction(SIGPIPE, &previous_pipe_, nullptr);
  ::sigprocmask(SIG_SETMASK, &previous_mask_, nullptr);
}

std::vector<int> SignalChannel::take() {
  std::vector<int> signals;
  signalfd_siginfo info{};
  for (;;) {
    const ssize_t n = ::read(fd_, &info, sizeof info);
    if (n == static_cast<ssize_t>(sizeof info)) {
      signals.push_back(static_cast<int>(info.ssi_signo));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return signals;
  }
}

std::optional<std::filesystem::path> find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest = path;
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : std::string(dir)) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

}  // namespace uavcov::tools
