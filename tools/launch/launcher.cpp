#include "launcher.hpp"

#include "exit_status.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <system_error>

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

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(sig);
  }
}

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

}  // namespace

struct Child {
  explicit Child(ChildSpec s) : spec(std::move(s)) {}

  ChildSpec spec;
  std::unique_ptr<ChildProcess> process;
  OutputSplitter splitters[2];  // indexed by ChildProcess::Stream
  LineTail tail{kTailLines};    // its stderr, for the error report
  std::optional<Clock::time_point> terminated_at;  // we sent SIGTERM
  std::optional<Clock::time_point> killed_at;      // we sent SIGKILL

  std::string prefix() const { return "[" + spec.label + "]"; }
  bool stopped_by_us() const { return terminated_at || killed_at; }
  // Still to be waited for: alive, and not a SIGKILLed process the kernel has not let go of.
  bool pending(Clock::time_point now) const {
    return process->running() && !(killed_at && now >= *killed_at + kReapGrace);
  }
};

Launcher::Launcher(Console& console, SignalChannel& signals,
                   std::function<RunSummary(const std::filesystem::path&)> summarize)
    : console_(console), signals_(signals), summarize_(std::move(summarize)) {}

Launcher::~Launcher() = default;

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
  // A UAV that flew the mission and then failed while leaving the bus (kExitTeardown), or any UAV
  // once the world has ended, leaves a report that does not depend on it any more: a warning.
  const bool after_the_mission =
      world_ended_ || (status.signal == 0 && status.code == kExitTeardown);
  if (c.spec.role == Role::uav && after_the_mission) {
    // The mission is over and its report does not depend on this UAV any more.
    console_.note("uavcov run: warning: " + c.spec.label + " ended badly after the mission (" +
                  status.describe() + ")" + tail_text(c));
    return;
  }
  // A UAV that dies in flight leaves the team; the world reassigns its targets to the others (as
  // when the processes run by hand). Only the last UAV's death leaves nobody to fly on.
  if (c.spec.role == Role::uav && !strict_) {
    lost_.push_back(&c);
    const auto uavs = std::count_if(children_.begin(), children_.end(),
                                    [](const auto& k) { return k->spec.role == Role::uav; });
    if (static_cast<std::ptrdiff_t>(lost_.size()) < uavs) {
      console_.error("uavcov run: " + c.spec.label + " died during the mission (" +
                     status.describe() + ")" + tail_text(c));
      console_.note("uavcov run: the team flies on without it (--strict stops the run instead)");
      return;
    }
  }
  // A monitor that dies in flight loses only the statistics since its last checkpoint commit and
  // while no monitor listens: a new one merges what it wrote. Once the world has ended there is
  // no mission left to join, and a monitor that keeps dying is a failure; so is one refused its
  // arguments, or one that ended its report and then failed leaving the bus (as before).
  const bool died = status.signal != 0 || (status.code != kExitUsage && status.code != kExitTeardown);
  if (c.spec.role == Role::monitor && died && !strict_ && !world_ended_ &&
      monitor_restarts_ < kMaxMonitorRestarts) {
    console_.error("uavcov run: the monitor died during the mission (" + status.describe() + ")" +
                   tail_text(c));
    monitor_to_restart_ = &c;
    return;
  }
  if (failure_ == nullptr) failure_ = &c;
}

bool Launcher::restart_monitor() {
  ChildSpec spec = monitor_to_restart_->spec;
  monitor_to_restart_ = nullptr;
  ++monitor_restarts_;
  console_.note("uavcov run: starting the monitor again (" + std::to_string(monitor_restarts_) +
                " of at most " + std::to_string(kMaxMonitorRestarts) +
                "); it merges what the dead one checkpointed (--strict stops the run instead)");
  if (spec.restart_participant_id >= 0) {
    spec.args.insert(spec.args.end(),
                     {"--participant-id",
                      std::to_string(spec.restart_participant_id + monitor_restarts_ - 1)});
  }
  try {
    start(spec);
  } catch (const std::system_error& e) {
    console_.error(std::string("uavcov run: ") + e.what());
    return false;
  }
  return true;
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
    if (monitor_to_restart_ != nullptr && !restart_monitor()) {
      stop_all(kStopGrace);
      return kExitFailure;
    }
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
      console_.summary(summarize_(report).text + "  report: " + (out / "report.md").string() +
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
  RunSummary summary;
  try {
    summary = summarize_(report);
    console_.summary(summary.text + "  report: " + (out / "report.md").string() + "\n");
  } catch (const std::runtime_error& e) {
    console_.error(std::string("uavcov run: ") + e.what());
    return kExitFailure;
  }
  // A wrong result never exits 0: a mission cut short is a failure, whoever ended it.
  if (!summary.complete) {
    console_.error("uavcov run: the mission was cut short before its last tick (" +
                   (out / "report.md").string() + " says by whom)");
    return kExitFailure;
  }
  if (monitor_overdue_) return kExitFailure;
  // A restarted monitor's report stands for what it covers, but a statistic over ticks it lacks
  // is not the mission's: a restart that lost no tick is a success, one that lost some is not.
  if (monitor_restarts_ > 0) {
    const std::string restarts = "the monitor was restarted " + std::to_string(monitor_restarts_) +
                                 " time(s) during the mission";
    if (summary.ticks_missed > 0) {
      console_.error("uavcov run: " + restarts + " and its report lacks " +
                     std::to_string(summary.ticks_missed) +
                     " ticks (the summary says which; exit status " +
                     std::to_string(kExitStatisticsLost) + ")");
      return kExitStatisticsLost;
    }
    console_.note("uavcov run: " + restarts + "; its report lacks no tick");
  }
  if (!lost_.empty()) {
    std::string labels;
    for (const Child* c : lost_) labels += (labels.empty() ? "" : ", ") + c->spec.label;
    console_.error("uavcov run: the mission flew to its end without " + labels +
                   ", lost during it (exit status " + std::to_string(kExitUavLost) + ")");
    return kExitUavLost;
  }
  // A UAV whose process ran on but that the team ended without (it never joined before the
  // start timeout, or was taken for lost and never came back) is as lost to the result.
  if (!summary.absent_at_end.empty()) {
    std::string labels;
    for (const std::string& uav : summary.absent_at_end) labels += (labels.empty() ? "" : ", ") + uav;
    console_.error("uavcov run: the mission ended without " + labels +
                   ", out of the team (the report's team changes; exit status " +
                   std::to_string(kExitUavLost) + ")");
    return kExitUavLost;
  }
  return kExitOk;
}

}  // namespace uavcov::tools
