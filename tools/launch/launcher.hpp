#pragma once
// The launcher of `uavcov run`: starts the processes of a run as children, streams their output,
// stops them all cleanly on a child's failure or on Ctrl-C, and bounds every wait.
#include "child_output.hpp"
#include "child_process.hpp"
#include "console.hpp"

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace uavcov::tools {

// A server (the discovery server) runs for the whole run and is stopped after the others.
enum class Role { tool, server, monitor, uav, world };

struct ChildSpec {
  Role role;
  std::string label;  // "monitor", "uav 2", "world": in prefixes and messages
  std::filesystem::path program;
  std::vector<std::string> args;
  // Started again (the monitor), the process gets `--participant-id` from here on: ports of its
  // own, not the killed one's, which the others may still hold mapped (participant.hpp). -1: none.
  int restart_participant_id = -1;
};

// Whether report.json is this run's: a file left by an earlier run into the same folder must not
// be printed as this run's result.
struct FileStamp {
  bool exists = false;
  ino_t inode = 0;
  timespec modified{};
};

// What `uavcov run` prints at the end, read back from the monitor's report.json, and whether
// that report says the mission flew to its last tick.
struct RunSummary {
  std::string text;
  bool complete = true;
  std::size_t ticks_missed = 0;  // ticks of the world's clock the report lacks
  // The UAVs the team ended without (a team change never followed by a return), as
  // "UAV 2 (left at 12.5 s)": whether or not their processes still ran.
  std::vector<std::string> absent_at_end;
};

struct Child;

class Launcher {
 public:
  using Clock = std::chrono::steady_clock;
  // `summarize` turns the monitor's report.json into the summary printed at the end.
  Launcher(Console& console, SignalChannel& signals,
           std::function<RunSummary(const std::filesystem::path&)> summarize);
  ~Launcher();
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  // Runs `fastdds shm clean`, bounded. Its failure is only a warning: the run may still work.
  void clean_shared_memory(const std::filesystem::path& fastdds);
  // A UAV or the monitor that dies during the mission stops the run (exit 1), as every other
  // child does. By default the team flies on without the UAV (the run exits kExitUavLost at the
  // end), and the monitor is started again with the same arguments, so that it merges the
  // checkpoint the dead one wrote into its --out folder (at most kMaxMonitorRestarts times).
  void set_strict(bool strict) { strict_ = strict; }
  static constexpr int kMaxMonitorRestarts = 3;
  // Starts the plan in order, waits for the mission, and returns the exit code of `uavcov run`.
  int run(const std::vector<ChildSpec>& plan, const std::filesystem::path& out,
          std::optional<Clock::duration> limit);

 private:
  Child& start(const ChildSpec& spec);
  // The monitor died during the mission: another one, on the same --out.
  bool restart_monitor();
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
  void stop_all(std::chrono::seconds grace);
  std::string tail_text(const Child& c) const;
  int interrupted(const std::filesystem::path& out, const FileStamp& before);
  int failed(const std::filesystem::path& out, const FileStamp& before);
  int finish(const std::filesystem::path& out, const FileStamp& before);

  Console& console_;
  SignalChannel& signals_;
  std::function<RunSummary(const std::filesystem::path&)> summarize_;
  bool strict_ = false;
  std::vector<const Child*> lost_;  // UAVs that died during the mission (not strict)
  const Child* monitor_to_restart_ = nullptr;  // died in flight; started again by run()
  int monitor_restarts_ = 0;
  std::vector<std::unique_ptr<Child>> children_;
  int stop_signal_ = 0;   // the first SIGINT/SIGTERM/SIGHUP received
  int stop_signals_ = 0;  // how many
  bool stopping_ = false;
  Child* failure_ = nullptr;                      // the first child that failed
  std::optional<Clock::time_point> world_ended_;  // the world exited 0: the mission is over
  bool monitor_overdue_ = false;
};

}  // namespace uavcov::tools
