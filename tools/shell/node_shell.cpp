#include "node_shell.hpp"

#include "exit_status.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <random>
#include <system_error>

namespace po = boost::program_options;

namespace uavcov::shell {

namespace {

// Written next to the file and renamed over it, so that a reader never sees half a word.
void write_status(const std::filesystem::path& file, const std::string& state) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << state << '\n';
  }
  std::error_code ignored;
  std::filesystem::rename(temporary, file, ignored);
}

// Once the node is done and well, an abort while the participant leaves the bus (Fast DDS 2.9.1,
// exit_status.hpp) must not turn a flown mission into a crash: the process says so and exits with
// kExitTeardown. Only async-signal-safe calls here.
void on_abort_after_the_mission(int) {
  static constexpr char kLine[] =
      "uavcov: Fast DDS aborted while this process left the bus, after its work was done\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, kLine, sizeof kLine - 1);
  ::_exit(kExitTeardown);
}

void guard_the_teardown() {
  struct sigaction action {};
  action.sa_handler = on_abort_after_the_mission;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGABRT, &action, nullptr);
}

}  // namespace

void add_shell_options(po::options_description& options, ShellOptions& shell) {
  options.add_options()
      ("quiet,q", po::bool_switch(&shell.quiet), "print only errors")
      ("status-file", po::value(&shell.status_file),
       "keep the process's state in this file, one word (waiting, briefed, flying, holding, "
       "finishing, finished, failed), replaced atomically on every change: for healthchecks");
  wire::add_bus_options(options, shell.bus);
}

StderrLog::StderrLog(std::string prefix, bool quiet)
    : prefix_(std::move(prefix)), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}

void StderrLog::write(nodes::Level level, std::string_view line) {
  if (quiet_ && level != nodes::Level::error) return;
  if (level == nodes::Level::progress && tty_) {
    std::cerr << "\r\033[K" << line << std::flush;
    progress_shown_ = true;
    return;
  }
  if (progress_shown_) {
    std::cerr << "\r\033[K";
    progress_shown_ = false;
  }
  std::cerr << prefix_ << ": " << line << std::endl;
}

std::uint64_t random_session() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) | device();
}

int run(nodes::Node& node, wire::DdsBus& bus, wire::StopSignal& stop, const nodes::Timebase& time,
        const ShellOptions& options, Batching batching) {
  // A handler on the receive thread may leave the node wanting its poll now (the mission's end):
  // only then is the main thread woken, not after every tick.
  bus.after_arrival([&] {
    if (node.next_poll() <= time.now()) stop.doorbell().ring();
  });
  std::string shown;
  bool stopping = false;
  bus.exclusive([&] { node.start(); });
  for (;;) {
    bool done = false;
    double wait = 0.0;
    bus.exclusive([&] {
      if (stop.requested() && !stopping) {
        stopping = true;
        node.stop();
      }
      node.poll();
      if (!options.status_file.empty() && node.state_name() != shown) {
        shown = node.state_name();
        write_status(options.status_file, shown);
      }
      done = node.done();
      wait = std::clamp(node.next_poll() - time.now(), 0.0, batching.max_wait);
    });
    if (done) break;
    bus.spin(wait, batching.rings);
  }
  bus.exclusive([&] { bus.after_arrival({}); });
  const int status = node.exit_status();
  if (status == kExitOk) guard_the_teardown();
  return status;
}

}  // namespace uavcov::shell
