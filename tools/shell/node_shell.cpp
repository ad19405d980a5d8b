#include "node_shell.hpp"

#include "exit_status.hpp"

#include <signal.h>
#include <unistd.h>

#include <fastdds/dds/log/Log.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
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

// One lock for every line on stderr, whichever thread writes it (Fast DDS logs from its own).
// Never destroyed: Fast DDS's log thread may still write while the process exits.
std::mutex& stderr_mutex() {
  static auto* m = new std::mutex;
  return *m;
}

// A progress line is on the terminal, to be cleared before the next line. Under stderr_mutex().
bool& progress_shown() {
  static bool shown = false;
  return shown;
}

const char* severity(nodes::Level level) {
  switch (level) {
    case nodes::Level::error: return "ERROR";
    case nodes::Level::warning: return "WARN";
    case nodes::Level::info:
    case nodes::Level::progress: return "INFO";
    case nodes::Level::debug: return "DEBUG";
  }
  return "INFO";
}

std::int64_t wall_nanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void write_line(nodes::Level level, std::string_view name, std::string_view text) {
  const std::string line = log_line(level, wall_nanoseconds(), name, text);
  const std::lock_guard<std::mutex> guard(stderr_mutex());
  if (progress_shown()) {
    std::cerr << "\r\033[K";
    progress_shown() = false;
  }
  std::cerr << line << std::endl;
}

enum class DdsLog { off, error, warning, info };

std::optional<DdsLog> parse_dds_log(const std::string& name) {
  if (name == "off") return DdsLog::off;
  if (name == "error") return DdsLog::error;
  if (name == "warning") return DdsLog::warning;
  if (name == "info") return DdsLog::info;
  return std::nullopt;
}

// Fast DDS's log entries, as lines of ours.
class FastDdsConsumer final : public eprosima::fastdds::dds::LogConsumer {
 public:
  FastDdsConsumer(std::string name, nodes::Level shown) : name_(std::move(name)), shown_(shown) {}
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    using Kind = eprosima::fastdds::dds::Log::Kind;
    const nodes::Level level = entry.kind == Kind::Error     ? nodes::Level::error
                               : entry.kind == Kind::Warning ? nodes::Level::warning
                                                             : nodes::Level::debug;
    if (level > shown_) return;
    const char* category = entry.context.category != nullptr ? entry.context.category : "";
    write_line(level, name_, std::string("Fast DDS ") + category + ": " + entry.message);
  }

 private:
  std::string name_;
  nodes::Level shown_;
};

void guard_the_teardown() {
  struct sigaction action {};
  action.sa_handler = on_abort_after_the_mission;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGABRT, &action, nullptr);
}

}  // namespace

void add_shell_options(po::options_description& options, ShellOptions& shell) {
  options.add_options()
      ("version", "print the version and exit")
      ("quiet,q", po::bool_switch(&shell.log.quiet), "print only errors")
      ("verbose,v", po::bool_switch(&shell.log.verbose),
       "print debug lines too (matching of readers and writers, every dropped sample)")
      ("dds-log", po::value(&shell.log.dds_log)->default_value("error"),
       "Fast DDS's own log from this level up: off, error, warning or info (info only where "
       "the Fast DDS library was built with it; Debian's is not)")
      ("status-file", po::value(&shell.status_file),
       "keep the process's state in this file, one word (waiting, briefed, flying, holding, "
       "finishing, finished, failed), replaced atomically on every change: for healthchecks");
  wire::add_bus_options(options, shell.bus);
}

bool is_dds_log_level(const std::string& name) { return parse_dds_log(name).has_value(); }

void check_shell_options(const ShellOptions& shell) {
  if (shell.log.quiet && shell.log.verbose) throw po::error("give --quiet or --verbose, not both");
  if (!is_dds_log_level(shell.log.dds_log)) {
    throw po::error("--dds-log must be off, error, warning or info, got '" + shell.log.dds_log +
                    "'");
  }
}

std::string log_line(nodes::Level level, std::int64_t epoch_ns, std::string_view name,
                     std::string_view text) {
  char stamp[40];
  std::snprintf(stamp, sizeof stamp, "%lld.%09lld",
                static_cast<long long>(epoch_ns / 1'000'000'000),
                static_cast<long long>(epoch_ns % 1'000'000'000));
  std::string line;
  line.reserve(text.size() + name.size() + 40);
  line.append("[").append(severity(level)).append("] [").append(stamp).append("] [");
  line.append(name).append("]: ").append(text);
  return line;
}

StderrLog::StderrLog(std::string name, const LogOptions& options)
    : name_(std::move(name)),
      shown_(options.quiet     ? nodes::Level::error
             : options.verbose ? nodes::Level::debug
                               : nodes::Level::progress),
      tty_(isatty(STDERR_FILENO) != 0) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::Log::ClearConsumers();
  const DdsLog level = parse_dds_log(options.dds_log).value_or(DdsLog::error);
  if (level == DdsLog::off) return;  // no consumer: every entry is dropped, errors too
  fdds::Log::SetVerbosity(level == DdsLog::info      ? fdds::Log::Kind::Info
                          : level == DdsLog::warning ? fdds::Log::Kind::Warning
                                                     : fdds::Log::Kind::Error);
  fdds::Log::RegisterConsumer(std::make_unique<FastDdsConsumer>(name_, shown_));
}

void StderrLog::write(nodes::Level level, std::string_view line) {
  if (level > shown_) return;
  if (level == nodes::Level::progress && tty_) {
    const std::lock_guard<std::mutex> guard(stderr_mutex());
    std::cerr << "\r\033[K" << line << std::flush;
    progress_shown() = true;
    return;
  }
  write_line(level, name_, line);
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
