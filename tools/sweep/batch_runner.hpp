#pragma once
// Many in-process missions at once, for `uavcov sweep` and `uavcov figure`. The core is pure
// (no globals, counter-based random numbers), so each worker thread runs whole missions on its
// own objects; results come back in job order, whatever order they finished in.
#include "mission_report.hpp"
#include "scenario.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace uavcov::tools {

struct BatchJob {
  Scenario scenario;              // loaded and validated by the caller, in the calling thread
  std::filesystem::path folder;   // report folder to write; empty: keep the summary only
};

struct BatchResult {
  // The report without its per-tick rows (trajectories, visits), which a sweep does not need;
  // the report folder, when written, has them.
  MissionReport report;
  double wall_s = 0.0;
  std::string error;  // empty when the run succeeded
};

// Called from the calling thread after each job finishes: (jobs done, jobs in all).
using BatchProgress = std::function<void(std::size_t, std::size_t)>;

// Runs every job on `threads` worker threads (at least 1, at most the number of jobs).
std::vector<BatchResult> run_batch(const std::vector<BatchJob>& jobs, unsigned threads,
                                   const BatchProgress& progress = {});

// Default worker count: the machine's cores.
unsigned default_threads();

// A progress display for batches: a bar redrawn in place on a terminal, otherwise a plain line
// at every tenth of the work (so a log stays short).
class BatchProgressDisplay {
 public:
  explicit BatchProgressDisplay(std::string label, bool quiet = false);
  void operator()(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool quiet_;
  bool terminal_;
  std::size_t last_decile_ = 0;
  double started_;
};

}  // namespace uavcov::tools
