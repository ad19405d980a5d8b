#pragma once
// What the world, UAV and monitor nodes have in common: the time they read, where they say what
// they do, and the entry points a shell drives them through. A node is single-threaded code:
// its shell (tools/shell over DDS, the in-process runner and the protocol tests over MemoryBus)
// calls start(), poll() and stop(), and the bus calls its handlers, never two at once.
#include <limits>
#include <string>
#include <string_view>

namespace uavcov::nodes {

// Monotonic seconds. The DDS shell reads the steady clock; the in-process runner and the tests
// move a manual clock, so that every timeout of the protocol can be tested without waiting.
class Timebase {
 public:
  virtual ~Timebase() = default;
  virtual double now() const = 0;
};

class ManualTimebase final : public Timebase {
 public:
  double now() const override { return now_; }
  void advance_to(double t) {
    if (t > now_) now_ = t;
  }

 private:
  double now_ = 0.0;
};

// From the most severe; a log shows the levels up to a threshold (--quiet: errors, --verbose:
// everything).
enum class Level { error, warning, info, progress, debug };

class Log {
 public:
  virtual ~Log() = default;
  virtual void write(Level level, std::string_view line) = 0;
  void error(std::string_view line) { write(Level::error, line); }
  void warning(std::string_view line) { write(Level::warning, line); }
  void info(std::string_view line) { write(Level::info, line); }
  void debug(std::string_view line) { write(Level::debug, line); }
};

class NullLog final : public Log {
 public:
  void write(Level, std::string_view) override {}
};

inline constexpr double kNever = std::numeric_limits<double>::infinity();

class Node {
 public:
  virtual ~Node() = default;
  // Makes the node's first readers and writers.
  virtual void start() = 0;
  // Timers: called when next_poll() has come, and after every batch of samples.
  virtual void poll() = 0;
  // When poll() wants to run next (Timebase seconds; kNever: only on samples).
  virtual double next_poll() const = 0;
  // A stop signal: wind down as the protocol says (the world tells everyone the mission ends).
  virtual void stop() = 0;
  virtual bool done() const = 0;
  // The process exit status once done (exit_status.hpp).
  virtual int exit_status() const = 0;
  // The node's state, one word (waiting, briefed, flying, ...): logs, status files, tests.
  virtual std::string state_name() const = 0;
};

}  // namespace uavcov::nodes
