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
  std::size_t run = 0;  // 1-based number of the point in the whole grid (the CSV's run column)
  BatchResult result;
};

// The seeds every combination flies with, first..last inclusive: held-out seeds (11..30) are
// as easy to ask for as the first ten.
struct SeedRange {
  std::uint64_t first = 1;
  std::uint64_t last = 10;
  std::uint64_t count() const { return last - first + 1; }
  bool operator==(const SeedRange&) const = default;
};

// "N" (seeds 1..N) or "FIRST:LAST" (inclusive), whole numbers from 1, at most `max_count` seeds.
// @throws SweepSyntaxError naming the argument and what is wrong.
SeedRange parse_sweep_seeds(const std::string& text, std::uint64_t max_count);

// The sweep itself sets each run's seed: `--set seed=...` would be overridden without a word.
// @throws SweepSyntaxError when `key` is the scenario's seed.
void refuse_seed_override(const std::string& key);

// Every combination of the axes' values (the first axis varies slowest), each with every seed of
// `seeds`.
std::vector<SweepPoint> sweep_points(const std::vector<SweepAxis>& axes, const SeedRange& seeds);

// One share of a grid, so that machines can each run one (`--shard I/N`): shard `index` of
// `count` holds the runs r (1-based, grid order) with (r - 1) mod count = index - 1. Dealt round
// like cards rather than cut in blocks, so that each shard gets every region of the grid and
// the shards take about as long.
struct SweepShard {
  std::uint64_t index = 1;  // 1 ... count
  std::uint64_t count = 1;
  bool holds(std::size_t run) const { return (run - 1) % count == index - 1; }
  bool whole() const { return count == 1; }
};

// "I/N" with 1 <= I <= N. @throws SweepSyntaxError naming what is wrong.
SweepShard parse_sweep_shard(const std::string& text);

// The missions of a sweep (or of one shard of it), not yet run: one job per point, in grid order.
struct SweepPlan {
  std::vector<SweepPoint> points;
  std::vector<std::size_t> runs;  // each point's 1-based number in the whole grid
  std::vector<BatchJob> jobs;
};

// Loads the scenario for every point of the shard (so a bad value fails before anything runs).
// `folders`: when not empty, each run writes its report folder under it.
// @throws ScenarioError for the first point whose scenario does not validate.
SweepPlan plan_sweep(const std::string& scenario_file, const std::vector<std::string>& fixed_overrides,
                     const std::vector<SweepAxis>& axes, const SeedRange& seeds,
                     const std::filesystem::path& folders = {}, const SweepShard& shard = {});

// The plan's points with the results of its jobs (in job order).
std::vector<SweepRun> sweep_runs(const SweepPlan& plan, std::vector<BatchResult> results);

// plan_sweep, then run_batch, then sweep_runs.
// @throws ScenarioError for the first point whose scenario does not validate.
std::vector<SweepRun> run_sweep(const std::string& scenario_file,
                                const std::vector<std::string>& fixed_overrides,
                                const std::vector<SweepAxis>& axes, const SeedRange& seeds,
                                unsigned threads, const BatchProgress& progress,
                                const std::filesystem::path& folders = {},
                                const SweepShard& shard = {});

// The CSV: run, one column per axis, seed, tau_s, then further metrics of the run (the columns
// are documented in docs/figures.md). A shard's CSV has the rows of its runs, numbered as in
// the whole grid.
std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRun>& runs);

// What a sweep was and how long it took, written beside its CSV as sweep.json
// (docs/figures.md): enough to check that shards belong to one sweep, and to join them.
struct SweepManifest {
  struct ShardTiming {
    std::uint64_t index = 1;
    std::size_t runs = 0;
    double wall_s = 0.0;
    unsigned threads = 1;
    double missions_per_s = 0.0;
    std::string host;
  };
  std::string scenario;         // the file as given on the command line
  std::string scenario_digest;  // FNV-1a 64 of the file's bytes, hex: the same file elsewhere
  std::vector<std::string> fixed_overrides;
  std::vector<SweepAxis> axes;
  SeedRange seeds;
  SweepShard shard;             // {1, 1}: the whole grid
  std::size_t grid_runs = 0;    // runs in the whole grid
  // The run(s) that made the CSV: one for a sweep or a shard, one per shard after a merge.
  std::vector<ShardTiming> timings;
};

// FNV-1a 64 of a file's bytes, as 16 hex digits. @throws std::runtime_error when unreadable.
std::string file_digest(const std::filesystem::path& file);

std::string sweep_manifest_json(const SweepManifest& manifest);

class SweepMergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// @throws SweepMergeError naming `source` and what is wrong.
SweepManifest parse_sweep_manifest(const std::string& json_text, const std::string& source);

// Joins shards' CSVs (any order) into the CSV the whole sweep writes, byte for byte: rows by
// run number, the per-target columns of every shard. `sources` name them in errors.
// @throws SweepMergeError when a run is missing or given twice, or the columns do not agree.
std::string merge_sweep_csvs(const std::vector<std::string>& csvs,
                             const std::vector<std::string>& sources, std::size_t grid_runs);

// The shards' manifests, checked to be the N shards of one sweep, each once.
// @throws SweepMergeError naming the folder that does not fit.
SweepManifest merge_sweep_manifests(const std::vector<SweepManifest>& shards,
                                    const std::vector<std::string>& sources);

// The runs of a sweep CSV as print_sweep_table needs them (point, seed, tau, error): for the
// table of a merged sweep, whose runs are only in its CSV. tau is the CSV's, to 3 decimals.
// @throws SweepMergeError when the CSV does not have the axes' columns.
std::vector<SweepRun> sweep_runs_from_csv(const std::string& csv, const std::vector<SweepAxis>& axes,
                                          const std::string& source);

// Median, smallest and largest tau of every combination, one line each, from the taus as the
// CSV has them (3 decimals).
void print_sweep_table(std::ostream& out, const std::vector<SweepAxis>& axes,
                       const std::vector<SweepRun>& runs);

}  // namespace uavcov::tools
