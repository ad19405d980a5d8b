// uavcov run: the distributed runtime in one command. Starts the monitor, one UAV per team
// member and the world as child processes over Fast DDS, streams their output, stops them all
// cleanly on a child's failure or on Ctrl-C, and prints the summary from the monitor's report.
#include "bus_options.hpp"
#include "certificates.hpp"
#include "child_output.hpp"
#include "child_process.hpp"
#include "commands.hpp"
#include "console.hpp"
#include "run_summary.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "terrain_factory.hpp"

#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace po = boost::program_options;

namespace uavcov::tools {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

// Every wait of the launcher is bounded by one of these.
constexpr seconds kUavGrace{10};      // after the world ends, for the UAVs to leave on their own
constexpr seconds kUavKillAfter{3};   // then from SIGTERM to SIGKILL
constexpr seconds kMonitorGrace{30};  // after the world ends, for the monitor to write its report
constexpr seconds kStopGrace{5};      // from SIGTERM to SIGKILL when stopping everything
constexpr seconds kReapGrace{2};      // after SIGKILL, for the kernel to hand the status back
constexpr seconds kShmCleanLimit{10};
constexpr std::size_t kTailLines = 20;

// A server (the discovery server) runs for the whole run and is stopped after the others.
enum class Role { tool, server, monitor, uav, world };

struct ChildSpec {
  Role role;
  std::string label;  // "monitor", "uav 2", "world": in prefixes and messages
  std::filesystem::path program;
  std::vector<std::string> args;
};

struct Child {
  explicit Child(ChildSpec s) : spec(std::move(s)) {}

  ChildSpec spec;
  std::unique_ptr<ChildProcess> process;
  OutputSplitter splitters[2];  // indexed by ChildProcess::Stream
  LineTail tail{kTailLines};    // its stderr, for the error report
  std::optional<Clock::time_point> terminated_at;  // we sent SIGTERM
  std::optional<Clock::time_point> killed_at;      // we sent SIGKILL
  bool flew_mission = false;  // a UAV that said it received the mission's last clock

  std::string prefix() const { return "[" + spec.label + "]"; }
  bool stopped_by_us() const { return terminated_at || killed_at; }
  // Still to be waited for: alive, and not a SIGKILLed process the kernel has not let go of.
  bool pending(Clock::time_point now) const {
    return process->running() && !(killed_at && now >= *killed_at + kReapGrace);
  }
};

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(sig);
  }
}

// Whether report.json is this run's: a file left by an earlier run into the same folder must not
// be printed as this run's result.
struct FileStamp {
  bool exists = false;
  ino_t inode = 0;
  timespec modified{};
};

FileStamp stamp(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {true, st.st_ino, st.st_mtim};
}

bool written_since(const FileStamp& before, const std::filesystem::path& path) {
  const FileStamp now = stamp(path);
  if (!now.exists) return false;
  return !before.exists || now.inode != before.inode ||
         now.modified.tv_sec != before.modified.tv_sec ||
         now.modified.tv_nsec != before.modified.tv_nsec;
}

class Launcher {
 public:
  Launcher(Console& console, SignalChannel& signals) : console_(console), signals_(signals) {}

  // Runs `fastdds shm clean`, bounded. Its failure is only a warning: the run may still work.
  void clean_shared_memory(const std::filesystem::path& fastdds);
  // Starts the plan in order, waits for the mission, and returns the exit code of `uavcov run`.
  int run(const std::vector<ChildSpec>& plan, const std::filesystem::path& out,
          std::optional<Clock::duration> limit);

 private:
  Child& start(const ChildSpec& spec);
  // Waits for output, exits or signals until `deadline` (no deadline: until something happens)
  // and handles what came.
  void pump(std::optional<Clock::time_point> deadline);
  void on_output(Child& c, ChildProcess::Stream s, std::string_view bytes);
  void show(Child& c, ChildProcess::Stream s, const OutputSplitter::Piece& piece);
  void on_exit(Child& c);
  void terminate(Child& c);
  void kill(Child& c);
  // SIGTERM to every child still running, SIGKILL to those still there after `grace` (at once
  // on a second Ctrl-C).
  void stop_all(seconds grace);
  std::string tail_text(const Child& c) const;
  int interrupted(const std::filesystem::path& out, const FileStamp& before);
  int failed(const std::filesystem::path& out, const FileStamp& before);
  int finish(const std::filesystem::path& out, const FileStamp& before);

  Console& console_;
  SignalChannel& signals_;
  std::vector<std::unique_ptr<Child>> children_;
  int stop_signal_ = 0;   // the first SIGINT/SIGTERM/SIGHUP received
  int stop_signals_ = 0;  // how many
  bool stopping_ = false;
  Child* failure_ = nullptr;                      // the first child that failed
  std::optional<Clock::time_point> world_ended_;  // the world exited 0: the mission is over
  bool monitor_overdue_ = false;
};

Child& Launcher::start(const ChildSpec& spec) {
  auto child = std::make_unique<Child>(spec);
  child->process = std::make_unique<ChildProcess>(spec.program, spec.args);
  children_.push_back(std::move(child));
  return *children_.back();
}

void Launcher::pump(std::optional<Clock::time_point> deadline) {
  std::vector<pollfd> fds;
  std::vector<std::pair<Child*, ChildProcess::Stream>> owners;
  fds.push_back({signals_.fd(), POLLIN, 0});
  for (auto& c : children_) {
    for (const auto s : {ChildProcess::Stream::out, ChildProcess::Stream::err}) {
      if (c->process->fd(s) < 0) continue;
      fds.push_back({c->process->fd(s), POLLIN, 0});
      owners.emplace_back(c.get(), s);
    }
  }
  int timeout_ms = -1;
  if (deadline) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(*deadline - Clock::now()).count();
    timeout_ms = static_cast<int>(std::clamp<long long>(left, 0, INT_MAX));
  }
  const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
  if (ready < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "poll");
  if (ready > 0 && fds[0].revents != 0) {
    for (const int sig : signals_.take()) {
      if (sig == SIGCHLD) continue;  // every pump reaps anyway
      if (stop_signal_ == 0) stop_signal_ = sig;
      ++stop_signals_;
    }
  }
  for (std::size_t i = 1; ready > 0 && i < fds.size(); ++i) {
    if (fds[i].revents == 0) continue;
    auto [child, stream] = owners[i - 1];
    std::string bytes;
    child->process->read_available(stream, bytes);
    if (!bytes.empty()) on_output(*child, stream, bytes);
  }
  // A SIGCHLD may stand for several exits: ask about every child.
  for (std::size_t i = 0; i < children_.size(); ++i) {
    Child& c = *children_[i];
    if (!c.process->reap()) continue;
    // Whatever it wrote before exiting is in the pipes now: take it before judging the exit,
    // so that the error report has its last words.
    for (const auto s : {ChildProcess::Stream::out, ChildProcess::Stream::err}) {
      std::string bytes;
      c.process->read_available(s, bytes);
      if (!bytes.empty()) on_output(c, s, bytes);
      if (auto rest = c.splitters[static_cast<int>(s)].finish()) show(c, s, *rest);
    }
    console_.end_progress(c.prefix());
    on_exit(c);
  }
}

void Launcher::on_output(Child& c, ChildProcess::Stream s, std::string_view bytes) {
  OutputSplitter& splitter = c.splitters[static_cast<int>(s)];
  for (const auto& piece : splitter.feed(bytes)) show(c, s, piece);
  if (c.spec.role == Role::monitor) {
    if (auto pending = splitter.pending_progress()) {
      console_.progress(c.prefix(), *pending, false, true);
    }
  }
}

void Launcher::show(Child& c, ChildProcess::Stream s, const OutputSplitter::Piece& piece) {
  if (c.spec.role == Role::uav && piece.text.find(wire::kUavMissionEnded) != std::string::npos) {
    c.flew_mission = true;
  }
  if (c.spec.role == Role::tool || c.spec.role == Role::server) {
    c.tail.push(piece.text);  // shown only if it fails
    return;
  }
  if (piece.progress) {
    console_.progress(c.prefix(), piece.text, true, c.spec.role == Role::monitor);
    return;
  }
  if (s == ChildProcess::Stream::err) c.tail.push(piece.text);
  console_.line(c.prefix(), piece.text);
}

void Launcher::on_exit(Child& c) {
  const ExitStatus& status = *c.process->status();
  if (c.spec.role == Role::tool) return;
  if (c.spec.role == Role::world && status.ok()) world_ended_ = Clock::now();
  if (status.ok() || c.stopped_by_us() || stopping_) return;
  // Fast DDS 2.9.1 can abort a process while the team's participants leave together
  // (assertion in PDP::check_remote_participant_liveliness, seen with 32 and 64 UAVs): after the
  // mission's last clock that is a warning, not a failed run.
  if (c.spec.role == Role::uav && (world_ended_ || c.flew_mission)) {
    // The mission is over and its report does not depend on this UAV any more.
    console_.note("uavcov run: warning: " + c.spec.label + " ended badly after the mission (" +
                  status.describe() + ")" + tail_text(c));
    return;
  }
  if (failure_ == nullptr) failure_ = &c;
}

void Launcher::terminate(Child& c) {
  if (c.terminated_at || !c.process->running()) return;
  c.process->send(SIGTERM);
  c.terminated_at = Clock::now();
}

void Launcher::kill(Child& c) {
  if (c.killed_at || !c.process->running()) return;
  c.process->kill_group();
  c.killed_at = Clock::now();
}

std::string Launcher::tail_text(const Child& c) const {
  if (c.tail.lines().empty()) return ", with nothing on stderr";
  std::string text = ":";
  for (const std::string& line : c.tail.lines()) text += "\n  " + line;
  return text;
}

void Launcher::stop_all(seconds grace) {
  stopping_ = true;
  const int signals_before = stop_signals_;
  for (auto& c : children_) terminate(*c);
  for (;;) {
    const Clock::time_point now = Clock::now();
    const bool hurry = stop_signals_ > signals_before;  // Ctrl-C again: do not wait
    std::optional<Clock::time_point> next;
    const auto consider = [&next](Clock::time_point t) {
      if (!next || t < *next) next = t;
    };
    bool waiting = false;
    for (auto& c : children_) {
      if (!c->pending(now)) continue;
      waiting = true;
      if (!c->killed_at) {
        const Clock::time_point give_up = *c->terminated_at + grace;
        if (hurry || now >= give_up) {
          kill(*c);
          console_.error("uavcov run: " + c->spec.label +
                         (hurry ? " killed (interrupted again)"
                                : " did not stop within " + std::to_string(grace.count()) +
                                      " s of SIGTERM; killed"));
        } else {
          consider(give_up);
        }
      }
      if (c->killed_at) consider(*c->killed_at + kReapGrace);
    }
    if (!waiting) return;
    pump(next);
  }
}

void Launcher::clean_shared_memory(const std::filesystem::path& fastdds) {
  Child* c = nullptr;
  try {
    c = &start({Role::tool, "fastdds shm clean", fastdds, {"shm", "clean"}});
  } catch (const std::system_error& e) {
    console_.note(std::string("uavcov run: warning: ") + e.what());
    return;
  }
  const Clock::time_point deadline = Clock::now() + kShmCleanLimit;
  while (c->pending(Clock::now()) && stop_signal_ == 0) {
    if (Clock::now() >= deadline && !c->killed_at) {
      kill(*c);
      console_.note("uavcov run: warning: 'fastdds shm clean' did not finish within " +
                    std::to_string(kShmCleanLimit.count()) + " s; killed it");
    }
    pump(c->killed_at ? *c->killed_at + kReapGrace : deadline);
  }
  if (stop_signal_ != 0) stop_all(kStopGrace);
  const auto& status = c->process->status();
  if (status && !status->ok() && !c->stopped_by_us()) {
    console_.note("uavcov run: warning: 'fastdds shm clean' failed (" + status->describe() +
                  "); stale shared-memory segments may remain" + tail_text(*c));
  }
  children_.clear();
  stopping_ = false;
}

int Launcher::run(const std::vector<ChildSpec>& plan, const std::filesystem::path& out,
                  std::optional<Clock::duration> limit) {
  const Clock::time_point started = Clock::now();
  const FileStamp before = stamp(out / "report.json");
  if (stop_signal_ != 0) {  // interrupted during the shm clean: nothing started yet
    console_.note("uavcov run: " + signal_name(stop_signal_) + " received; nothing started");
    return 128 + stop_signal_;
  }
  for (const ChildSpec& spec : plan) {
    try {
      start(spec);
    } catch (const std::system_error& e) {
      console_.error(std::string("uavcov run: ") + e.what());
      stop_all(kStopGrace);
      return kExitFailure;
    }
  }
  for (;;) {
    if (stop_signal_ != 0) return interrupted(out, before);
    if (failure_ != nullptr) return failed(out, before);
    const Clock::time_point now = Clock::now();
    if (limit && now >= started + *limit) {
      console_.error("uavcov run: the run did not end within --timeout; stopping it");
      stop_all(kStopGrace);
      return kExitFailure;
    }
    std::optional<Clock::time_point> next;
    const auto consider = [&next](Clock::time_point t) {
      if (!next || t < *next) next = t;
    };
    if (limit) consider(started + *limit);
    bool waiting = false;
    for (auto& c : children_) {
      if (!c->pending(now) || c->spec.role == Role::server) continue;
      waiting = true;
      if (!world_ended_) continue;  // the mission runs: the world decides when it ends
      // The world has ended: the others get a grace period to finish on their own.
      const bool monitor = c->spec.role == Role::monitor;
      const seconds grace = monitor ? kMonitorGrace : kUavGrace;
      if (!c->terminated_at) {
        if (now < *world_ended_ + grace) {
          consider(*world_ended_ + grace);
          continue;
        }
        if (monitor) {
          monitor_overdue_ = true;
          console_.error("uavcov run: the monitor did not finish within " +
                         std::to_string(grace.count()) +
                         " s after the world ended; stopping it (its report covers what it saw)");
        } else {
          console_.note("uavcov run: " + c->spec.label + " still running " +
                        std::to_string(grace.count()) + " s after the world ended; stopping it");
        }
        terminate(*c);
      }
      if (!c->killed_at) {
        const Clock::time_point give_up =
            *c->terminated_at + (monitor ? kStopGrace : kUavKillAfter);
        if (now < give_up) {
          consider(give_up);
          continue;
        }
        kill(*c);
        console_.error("uavcov run: " + c->spec.label + " ignored SIGTERM; killed");
      }
      consider(*c->killed_at + kReapGrace);
    }
    if (!waiting) break;
    pump(next);
  }
  stop_all(kStopGrace);  // what is left: the servers
  return finish(out, before);
}

int Launcher::interrupted(const std::filesystem::path& out, const FileStamp& before) {
  const int sig = stop_signal_;
  console_.note("uavcov run: " + signal_name(sig) + " received; stopping every process");
  stop_all(kStopGrace);
  const std::filesystem::path report = out / "report.json";
  if (written_since(before, report)) {
    try {
      console_.summary(report_summary(report) + "  report: " + (out / "report.md").string() +
                       "\n");
    } catch (const std::runtime_error& e) {
      console_.error(std::string("uavcov run: ") + e.what());
    }
  }
  return 128 + sig;
}

int Launcher::failed(const std::filesystem::path& out, const FileStamp& before) {
  const Child& c = *failure_;
  console_.error("uavcov run: " + c.spec.label + " failed (" + c.process->status()->describe() +
                 ")" + tail_text(c));
  stop_all(kStopGrace);
  if (written_since(before, out / "report.json")) {
    console_.note("uavcov run: the monitor wrote a report for what it saw: " +
                  (out / "report.md").string());
  }
  return kExitFailure;
}

int Launcher::finish(const std::filesystem::path& out, const FileStamp& before) {
  const std::filesystem::path report = out / "report.json";
  if (!written_since(before, report)) {
    console_.error("uavcov run: the monitor ended without writing " + report.string());
    return kExitFailure;
  }
  try {
    console_.summary(report_summary(report) + "  report: " + (out / "report.md").string() + "\n");
  } catch (const std::runtime_error& e) {
    console_.error(std::string("uavcov run: ") + e.what());
    return kExitFailure;
  }
  return monitor_overdue_ ? kExitFailure : kExitOk;
}

// The folder holding uavcov-world, uavcov-uav and uavcov-monitor: the launcher's own, unless
// UAVCOV_BIN_DIR says otherwise (tests point it at fake children).
std::filesystem::path sibling_folder() {
  if (const char* dir = std::getenv("UAVCOV_BIN_DIR"); dir != nullptr && *dir != '\0') return dir;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(".") : self.parent_path();
}

bool positive_number(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0' && std::isfinite(value) && value > 0;
}

// What the command line asks for.
struct RunRequest {
  ScenarioOptions scenario;
  std::string out;
  std::string mode;
  std::string rate;  // kept as typed: the world parses it
  std::string barrier_timeout;  // likewise
  std::optional<std::filesystem::path> discovery_server;  // --discovery-server alone: fastdds to start
  double timeout_s = 0;
  bool quiet = false;
  wire::BusCommandLine bus;
  bool secure = false;
  std::string certs;  // --secure: where the certificates are made or reused
};

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// The processes to start, in order: the monitor first, so that it sees every tick, and the
// world last, because it waits for the others.
std::vector<ChildSpec> make_plan(const RunRequest& request, const Scenario& scenario,
                                 const std::filesystem::path& bin) {
  const std::vector<std::string> bus = wire::bus_arguments(request.bus);
  std::vector<ChildSpec> plan;
  if (request.discovery_server) {
    const auto [host, port] = wire::parse_host_port(request.bus.discovery_server);
    plan.push_back({Role::server, "discovery server", *request.discovery_server,
                    {"discovery", "-i", "0", "-l", host, "-p", std::to_string(port)}});
  }
  std::vector<std::string> monitor_args = {"--out", request.out};
  append(monitor_args, bus);
  plan.push_back({Role::monitor, "monitor", bin / "uavcov-monitor", monitor_args});
  for (const UavSpec& uav : scenario.uavs) {
    // The roster's ids are unique, so the UAVs skip the duplicate-id check; in lockstep that
    // also spares them the teammates' reader that makes every UAV discover every other.
    std::vector<std::string> uav_args = {"--id", std::to_string(uav.id), "--id-check", "0"};
    append(uav_args, bus);
    plan.push_back({Role::uav, "uav " + std::to_string(uav.id), bin / "uavcov-uav", uav_args});
  }
  // The world loads the scenario itself, from the same file with the same options.
  std::vector<std::string> world_args;
  if (!request.scenario.file.empty()) world_args.push_back(request.scenario.file);
  if (request.scenario.seed) append(world_args, {"--seed", std::to_string(*request.scenario.seed)});
  for (const std::string& o : request.scenario.overrides) append(world_args, {"--set", o});
  if (!request.mode.empty()) append(world_args, {"--mode", request.mode});
  if (!request.rate.empty()) append(world_args, {"--rate", request.rate});
  if (!request.barrier_timeout.empty()) {
    append(world_args, {"--barrier-timeout", request.barrier_timeout});
  }
  append(world_args, bus);
  plan.push_back({Role::world, "world", bin / "uavcov-world", world_args});
  return plan;
}

// @throws ScenarioError
Scenario load_scenario(const ScenarioOptions& options) {
  return load_with_options(options);
}

// Parses and checks the command line. Returns an exit code when there is nothing to run (help,
// or bad usage, already reported).
std::optional<int> parse_request(const std::vector<std::string>& args, RunRequest& r) {
  po::options_description options("uavcov run [SCENARIO] [options]");
  options.add_options()("help,h", "show this help");
  add_scenario_options(options, r.scenario);
  options.add_options()
      ("out", po::value(&r.out), "report folder, written by the monitor "
                                 "(default: runs/<scenario>-seed<N>)")
      ("mode", po::value(&r.mode),
       "lockstep (deterministic, as fast as the machine allows) or realtime (paced by the wall "
       "clock); the world's default if unset")
      ("rate", po::value(&r.rate), "real-time factor for --mode realtime (2: twice real time)")
      ("barrier-timeout", po::value(&r.barrier_timeout),
       "lockstep: seconds a tick waits for a silent UAV (the world's default if unset)")
      ("timeout", po::value(&r.timeout_s)->default_value(0),
       "stop everything and fail if the run has not ended after this many seconds (0: no limit)")
      ("quiet,q", po::bool_switch(&r.quiet), "print only errors and the summary")
      ("secure", po::bool_switch(&r.secure),
       "DDS Security: make or reuse the team's certificates (see --certs) and pass --security "
       "to every process")
      ("certs", po::value(&r.certs), "--secure: certificate folder (default: <out>/certs)");
  po::options_description bus_options("bus options, passed to every process unchanged");
  wire::add_bus_options(bus_options, r.bus, true);
  options.add(bus_options);
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options << R"(
Starts uavcov-monitor, one uavcov-uav per UAV of the scenario's team and uavcov-world (no
SCENARIO: the embedded figure 9 mission) as separate processes talking over Fast DDS, after
'fastdds shm clean' when it is on PATH. Their output is shown prefixed with [world], [uav N] and
[monitor] on stderr; the summary goes to stdout. The executables are looked for beside uavcov,
or in $UAVCOV_BIN_DIR.

Ctrl-C stops every process cleanly (the monitor writes the report of what it saw). A process
that fails stops the run, and its last lines of stderr are shown.
Exit status: 0 done, 1 a process failed, 2 bad usage or scenario, 130/143 interrupted.
)";
    return kExitOk;
  }
  if (!r.mode.empty() && r.mode != "lockstep" && r.mode != "realtime") {
    std::cerr << "uavcov run: --mode must be lockstep or realtime, got '" << r.mode << "'\n";
    return kExitUsage;
  }
  if (!r.rate.empty() && !positive_number(r.rate)) {
    std::cerr << "uavcov run: --rate must be a positive number, got '" << r.rate << "'\n";
    return kExitUsage;
  }
  if (!(r.timeout_s >= 0) || !std::isfinite(r.timeout_s)) {
    std::cerr << "uavcov run: --timeout must be a number of seconds >= 0\n";
    return kExitUsage;
  }
  if (r.secure && !r.bus.security_dir.empty()) {
    std::cerr << "uavcov run: give --secure (certificates made or reused) or --security DIR "
                 "(ready-made ones), not both\n";
    return kExitUsage;
  }
  if (!r.certs.empty() && !r.secure) {
    std::cerr << "uavcov run: --certs needs --secure\n";
    return kExitUsage;
  }
  if (r.bus.discovery_server == wire::kStartDiscoveryServer) {
    r.discovery_server = find_on_path("fastdds");
    if (!r.discovery_server) {
      std::cerr << "uavcov run: --discovery-server without HOST:PORT starts 'fastdds discovery', "
                   "but fastdds is not on PATH (Debian: apt install fastdds-tools)\n";
      return kExitUsage;
    }
    r.bus.discovery_server = "127.0.0.1:11811";
  }
  try {
    wire::to_bus_options(r.bus, "launcher", "uavcov run");  // the children would refuse it later
  } catch (const std::invalid_argument& e) {
    std::cerr << "uavcov run: " << e.what() << "\n";
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  RunRequest request;
  if (const auto done = parse_request(args, request)) return *done;

  // The scenario is the launcher's to check: a bad file must stop the run before any process
  // starts, and it says which UAVs to start and where the report goes.
  Scenario scenario;
  try {
    scenario = load_scenario(request.scenario);
    // Also the terrain's: an unreadable elevation file or an altitude below (21) stops the run
    // here, before any process starts.
    make_flight_terrain(scenario);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov run: " << e.what() << "\n";
    return kExitFailure;
  }
  if (request.out.empty()) {
    request.out = "runs/" + scenario.name + "-seed" + std::to_string(scenario.seed);
  }
  if (request.secure) {
    // Every identity must be good before anything starts: a child refused by DDS Security
    // would otherwise fail the run halfway through discovery. (A ready-made --security DIR is
    // passed on unchanged like every bus option; each child checks its own files.)
    std::vector<int> ids;
    for (const UavSpec& uav : scenario.uavs) ids.push_back(uav.id);
    const std::vector<std::string> identities = team_identities(ids);
    try {
      if (request.certs.empty()) request.certs = request.out + "/certs";
      const CertificateReport made = ensure_certificates(request.certs, identities, false);
      if (!request.quiet && !made.created.empty()) {
        std::cerr << "uavcov run: made certificates for " << made.created.size()
                  << " identities in " << request.certs << "\n";
      }
      request.bus.security_dir = request.certs;
    } catch (const std::exception& e) {
      std::cerr << "uavcov run: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  const std::vector<ChildSpec> plan = make_plan(request, scenario, sibling_folder());
  for (const ChildSpec& spec : plan) {
    if (::access(spec.program.c_str(), X_OK) != 0) {
      std::cerr << "uavcov run: cannot run " << spec.program.string() << ": "
                << std::strerror(errno)
                << " (build it, or point UAVCOV_BIN_DIR at the folder that holds uavcov-world, "
                   "uavcov-uav and uavcov-monitor)\n";
      return kExitFailure;
    }
  }

  try {
    Console console(request.quiet);
    SignalChannel signals;
    Launcher launcher(console, signals);
    std::string ids;
    for (const UavSpec& uav : scenario.uavs) {
      ids += (ids.empty() ? "" : ", ") + std::to_string(uav.id);
    }
    console.note("uavcov run: " + scenario.name + " (seed " + std::to_string(scenario.seed) +
                 "), UAVs " + ids + ", report in " + request.out);
    // A process that crashed earlier leaves shared-memory segments that confuse the next run.
    if (const auto fastdds = find_on_path("fastdds")) launcher.clean_shared_memory(*fastdds);
    std::optional<Clock::duration> limit;
    if (request.timeout_s > 0) {
      limit = std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(request.timeout_s));
    }
    return launcher.run(plan, request.out, limit);
  } catch (const std::exception& e) {
    std::cerr << "uavcov run: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
