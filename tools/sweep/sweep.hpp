#pragma once
// Parameter sweeps: the cartesian product of --set ranges times a number of seeds, run in
// process (batch_runner.hpp), with one CSV row per run.
#include "batch_runner.hpp"

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::tools {

// One swept key and the values it takes, as the text --set receives.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

class SweepSyntaxError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "key=FIRST:LAST:STEP" (inclusive, values printed with the inputs' decimals), "key=a,b,c" or
// "key=value" (a fixed override: one value).
// @throws SweepSyntaxError naming the argument and what is wrong.
SweepAxis parse_sweep_axis(const std::string& argument);

struct SweepPoint {
  std::vector<std::string> values;  // one per axis
  std::uint64_t seed = 0;
};

struct SweepRun {
  SweepPoint point;
  BatchResult result;
};

// Every combination of the axes' values (the first axis varies slowest), each with seeds
// 1..seeds.
std::vector<SweepPoint> sweep_points(const std::vector<SweepAxis>& axes, std::uint64_t seeds);

// The missions of a sweep, not yet run: one job per point, in sweep order.
struct SweepPlan {
  std::vector<SweepPoint> points;
  std::vector<BatchJob> jobs;
};

// Loads the scenario for every point (so a bad value fails before anything runs). `folders`:
// when not empty, each run writes its report folder under it.
// @throws ScenarioError for the first point whose scenario does not validate.
SweepPlan plan_sweep(const std::string& scenario_file, const std::vector<std::string>& fixed_overrides,
                     const std::vector<SweepAxis>& axes, std::uint64_t seeds,
                     const std::filesystem::path& folders = {});

// The plan's points with the results of its jobs (in job order).
std::vector<SweepRun> sweep_runs(const SweepPlan& plan, std::vector<BatchResult> results);

// plan_sweep, then run_batch, then sweep_runs.
// @throws ScenarioError for the first point whose scenario does not validate.
std::vector<SweepRun> run_sweep(const std::string& scenario_file,
                                const std::vector<std::string>& fixed_overrides,
                                const std::vector<SweepAxis>& axes, std::uint64_t seeds,
                                unsigned threads, const BatchProgress& progress,
                                const std::filesystem::path& folders = {});

// The CSV: run, one column per axis, seed, tau_s, then further metrics of the run (the columns
// are documented in docs/figures.md).
std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRun>& runs);

// Median, smallest and largest tau of every combination, one line each.
void print_sweep_table(std::ostream& out, const std::vector<SweepAxis>& axes,
                       const std::vector<SweepRun>& runs);

}  // namespace uavcov::tools
