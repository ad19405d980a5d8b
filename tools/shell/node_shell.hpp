#pragma once
// The one skeleton of uavcov-world, uavcov-uav and uavcov-monitor (the Fast DDS example's
// shape): the options every node executable takes, its log on stderr, and the loop that drives
// a node over the DDS bus until it is done. A main parses its own options, builds its node and
// calls run(); nothing else.
#include "bus_options.hpp"
#include "dds_bus.hpp"
#include "node.hpp"
#include "stop_signal.hpp"

#include <boost/program_options.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

namespace uavcov::shell {

// How much the log tells (--quiet, --verbose) and how much of Fast DDS's own log it passes on
// (--dds-log).
struct LogOptions {
  bool quiet = false;    // errors only
  bool verbose = false;  // debug lines too
  std::string dds_log = "error";  // off, error, warning or info
};

struct ShellOptions {
  wire::BusCommandLine bus;
  LogOptions log;
  std::filesystem::path status_file;  // empty: none
};

// --version, --quiet, --verbose, --dds-log, --status-file and the bus options (bus_options.hpp).
void add_shell_options(boost::program_options::options_description& options, ShellOptions& shell);

// Whether `name` is a --dds-log level.
bool is_dds_log_level(const std::string& name);

// Checks what add_shell_options parsed. @throws boost::program_options::error
void check_shell_options(const ShellOptions& shell);

// The process's log on stderr, one line per message in the ROS 2 console format,
//   [INFO] [1734533112.123456789] [world]: flying 5000 ticks (lockstep)
// (severity, wall-clock seconds since the epoch, the process's name), so that tools reading
// ROS 2 logs read ours. On a terminal a progress line is redrawn in place instead. Fast DDS's
// own log goes through it too, as "[WARN] [...] [world]: Fast DDS RTPS_EDP: ...", from the
// verbosity of LogOptions::dds_log up. Thread-safe: Fast DDS logs from its own thread.
class StderrLog final : public nodes::Log {
 public:
  // Also routes Fast DDS's log here (its default consumer printed to stdout in its own format).
  StderrLog(std::string name, const LogOptions& options);
  void write(nodes::Level level, std::string_view line) override;

 private:
  std::string name_;
  nodes::Level shown_;  // the least severe level written
  bool tty_;
};

// One log line as StderrLog writes it (without its newline), at `epoch_ns` nanoseconds since
// the Unix epoch.
std::string log_line(nodes::Level level, std::int64_t epoch_ns, std::string_view name,
                     std::string_view text);

class SteadyTimebase final : public nodes::Timebase {
 public:
  double now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// How the loop waits for samples: after `rings` of them, or `max_wait` seconds at most. A node
// that takes its samples in batches (the monitor) pays one wake-up for many.
struct Batching {
  std::uint64_t rings = 1;
  double max_wait = 1.0;
};

// Runs `node` until it is done: start(), then handlers and poll() in turns, stop() on SIGINT or
// SIGTERM. Writes the node's state to the status file on every change. Returns its exit status;
// when that is 0, an abort in the teardown that follows exits with kExitTeardown instead.
int run(nodes::Node& node, wire::DdsBus& bus, wire::StopSignal& stop, const nodes::Timebase& time,
        const ShellOptions& options, Batching batching = {});

// A random 64-bit session number for this process.
std::uint64_t random_session();

}  // namespace uavcov::shell
