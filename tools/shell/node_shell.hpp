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

struct ShellOptions {
  wire::BusCommandLine bus;
  bool quiet = false;
  std::filesystem::path status_file;  // empty: none
};

// --quiet, --status-file and the bus options (bus_options.hpp).
void add_shell_options(boost::program_options::options_description& options, ShellOptions& shell);

// The process's log: "<prefix>: <line>" on stderr; progress lines redrawn in place on a terminal.
class StderrLog final : public nodes::Log {
 public:
  StderrLog(std::string prefix, bool quiet);
  void write(nodes::Level level, std::string_view line) override;

 private:
  std::string prefix_;
  bool quiet_;
  bool tty_;
  bool progress_shown_ = false;
};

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
