#pragma once
// Where the launcher's output goes. Children's lines and the launcher's own messages go to
// stderr, the final summary to stdout, so `uavcov run ... > summary.txt` keeps only the summary.
// On a terminal, progress (the monitor's '\r' line) is one live line at the bottom, redrawn in
// place and kept below the scrolling lines; anywhere else (a log file, CI) a progress update
// becomes an ordinary line at most once every few seconds.
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace uavcov::tools {

class Console {
 public:
  using Clock = std::chrono::steady_clock;

  // quiet: only errors and the summary. The live line needs stderr to be a terminal.
  explicit Console(bool quiet);
  ~Console();  // leaves a live line on screen as an ordinary line
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  bool quiet() const { return quiet_; }

  // An ordinary line of a child's output, `source` being its prefix ("[uav 1]").
  void line(const std::string& source, std::string_view text);
  // A message of the launcher itself, dropped when quiet.
  void note(std::string_view text);
  // A message shown even when quiet.
  void error(std::string_view text);
  // Text for stdout (the summary), shown even when quiet.
  void summary(std::string_view text);

  // A progress update from `source`. `complete`: ended by '\r' (not a half-written update).
  // `may_be_live`: this source may own the live line (the monitor's progress).
  void progress(const std::string& source, std::string_view text, bool complete,
                bool may_be_live);
  // The source's output has ended: its live line stays as an ordinary line; off a terminal its
  // last update, if the rate limit held it back, is printed now.
  void end_progress(const std::string& source);

 private:
  struct Throttle {
    std::optional<Clock::time_point> printed;
    std::string held;  // the latest update not printed yet
  };

  void write_err(std::string_view text);
  void clear_live();
  void draw_live();

  bool quiet_;
  bool terminal_;
  std::string live_source_;  // empty: no live line
  std::string live_text_;
  bool live_drawn_ = false;
  std::map<std::string, Throttle> throttles_;
};

}  // namespace uavcov::tools
