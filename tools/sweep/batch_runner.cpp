#include "batch_runner.hpp"

#include "mission_runner.hpp"
#include "report_files.hpp"
#include "terrain_factory.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace uavcov::tools {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The missions of a batch that fly over the same ground share one Terrain: figure 11's 1001 x 1001
// procedural grid took 0.3 s to build, more than the 500 s mission over it. A Terrain is
// immutable once built, so the worker threads read it without locks.
class TerrainCache {
 public:
  std::shared_ptr<const Terrain> get(const Scenario& s) {
    Entry* entry = nullptr;
    {
      const std::lock_guard lock(mutex_);
      entry = &entries_[key(s)];  // map nodes do not move
    }
    // One thread builds, the others wait for it; if building throws, the next caller retries.
    std::call_once(entry->built, [&] { entry->terrain = make_terrain(s); });
    return entry->terrain;
  }

 private:
  struct Entry {
    std::once_flag built;
    std::shared_ptr<const Terrain> terrain;
  };

  // Everything make_terrain reads.
  static std::string key(const Scenario& s) {
    const TerrainSpec& t = s.terrain;
    char numbers[256];
    std::snprintf(numbers, sizeof numbers, "%d %llu %d %.17g %.17g %d %.17g %.17g %.17g %.17g %.17g",
                  static_cast<int>(t.kind), static_cast<unsigned long long>(t.seed), t.hills,
                  t.max_height, t.hill_radius, t.ridges, t.resolution, t.height_scale,
                  t.height_offset, s.region.width, s.region.height);
    return std::string(numbers) + "|" + t.file + "|" + s.source_path;
  }

  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

BatchResult run_one(const BatchJob& job, TerrainCache& terrains) {
  BatchResult result;
  const double start = now_s();
  try {
    MissionReport report = run_in_process(job.scenario, terrains.get(job.scenario));
    result.wall_s = now_s() - start;
    report.counters["wall_time_s"] = result.wall_s;
    if (!job.folder.empty()) write_report_folder(job.folder, report);
    report.trajectories.clear();
    report.trajectories.shrink_to_fit();
    report.visits.clear();
    result.report = std::move(report);
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  return result;
}

}  // namespace

unsigned default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::vector<BatchResult> run_batch(const std::vector<BatchJob>& jobs, unsigned threads,
                                   const BatchProgress& progress) {
  std::vector<BatchResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable finished_one;
  std::size_t done = 0;
  TerrainCache terrains;

  const auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      BatchResult r = run_one(jobs[i], terrains);
      const std::lock_guard lock(mutex);
      results[i] = std::move(r);
      ++done;
      finished_one.notify_one();
    }
  };
  const unsigned count =
      std::clamp<unsigned>(threads, 1u, static_cast<unsigned>(std::max<std::size_t>(jobs.size(), 1)));
  std::vector<std::jthread> pool;
  for (unsigned t = 0; t < count; ++t) pool.emplace_back(worker);
  // Progress is reported from this thread, so the callback needs no locking of its own.
  std::size_t reported = 0;
  while (reported < jobs.size()) {
    std::unique_lock lock(mutex);
    finished_one.wait(lock, [&] { return done > reported; });
    const std::size_t now = done;
    lock.unlock();
    for (; reported < now;) {
      ++reported;
      if (progress) progress(reported, jobs.size());
    }
  }
  return results;  // the jthreads join here, after their last job
}

BatchProgressDisplay::BatchProgressDisplay(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), terminal_(isatty(STDERR_FILENO) != 0), started_(now_s()) {}

void BatchProgressDisplay::operator()(std::size_t done, std::size_t total) {
  if (quiet_ || total == 0) return;
  const double elapsed = now_s() - started_;
  const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total);
    char line[160];
    std::snprintf(line, sizeof line, "\r%s [%-*s] %zu/%zu  %.1f s  eta %.1f s\033[K", label_.c_str(),
                  kWidth, std::string(static_cast<std::size_t>(filled), '#').c_str(), done, total,
                  elapsed, eta);
    std::cerr << line << (done == total ? "\n" : "") << std::flush;
    return;
  }
  const std::size_t decile = done * 10 / total;
  if (decile > last_decile_ || done == total) {
    last_decile_ = decile;
    std::cerr << label_ << ": " << done << "/" << total << " runs, " << fixed(elapsed, 1) << " s\n";
  }
}

}  // namespace uavcov::tools
