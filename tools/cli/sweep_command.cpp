// uavcov sweep: tau over the cartesian product of --set ranges and seeds, in process; one share
// of it with --shard I/N, and `uavcov sweep merge` to join the shares run elsewhere.
#include "checked_options.hpp"
#include "commands.hpp"
#include "plot_script.hpp"
#include "report_files.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "sweep.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace uavcov::tools {

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SweepMergeError("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

std::string rate(double runs, double wall_s) { return fixed(wall_s > 0.0 ? runs / wall_s : 0.0, 1); }

// The first failed run's error on stderr; the number of failed runs.
std::size_t report_failures(const std::vector<SweepRun>& runs) {
  std::size_t failed = 0;
  for (const SweepRun& r : runs) {
    if (!r.result.error.empty()) {
      if (failed++ == 0) std::cerr << "uavcov sweep: a run failed: " << r.result.error << "\n";
    }
  }
  return failed;
}

int merge_command(const std::vector<std::string>& args) {
  std::vector<std::string> folders;
  std::string out;
  bool quiet = false, no_plot = false;
  po::options_description options("uavcov sweep merge DIR... [options]");
  options.add_options()
      ("help,h", "show this help")
      ("folder", po::value(&folders)->composing(), "the output folder of every shard")
      ("out", po::value(&out), "output folder (default: sweeps/<scenario>-<first key>)")
      ("no-plots", po::bool_switch(&no_plot), "write the CSV only")
      ("quiet,q", po::bool_switch(&quiet), "only the summary");
  po::positional_options_description positional;
  positional.add("folder", -1);
  bool help = false;
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    help = vm.count("help") > 0;
  } catch (const po::error& e) {
    std::cerr << "uavcov sweep merge: " << e.what() << "\n";
    return kExitUsage;
  }
  if (help) {
    std::cout << options
              << "\nJoins the folders that `uavcov sweep ... --shard I/N` wrote, one per shard, into "
                 "OUT/sweep.csv\n(the very bytes the whole sweep writes), OUT/sweep.json and "
                 "OUT/sweep.{png,svg}.\n";
    return kExitOk;
  }
  if (folders.empty()) {
    std::cerr << "uavcov sweep merge: give the folders of the shards (uavcov sweep ... --shard I/N)\n";
    return kExitUsage;
  }
  try {
    std::vector<SweepManifest> shards;
    std::vector<std::string> csvs, sources;
    for (const std::string& d : folders) {
      const fs::path folder(d);
      shards.push_back(parse_sweep_manifest(read_text(folder / "sweep.json"), (folder / "sweep.json").string()));
      csvs.push_back(read_text(folder / "sweep.csv"));
      sources.push_back((folder / "sweep.csv").string());
    }
    std::vector<std::string> manifest_sources;
    for (const std::string& d : folders) manifest_sources.push_back((fs::path(d) / "sweep.json").string());
    const SweepManifest merged = merge_sweep_manifests(shards, manifest_sources);
    const std::string csv_text = merge_sweep_csvs(csvs, sources, merged.grid_runs);
    const std::vector<SweepRun> runs = sweep_runs_from_csv(csv_text, merged.axes, "the merged CSV");
    if (out.empty()) {
      out = "sweeps/" + fs::path(merged.scenario).stem().string() + "-" +
            (merged.axes.empty() ? std::string("merged") : merged.axes.front().key);
    }
    const fs::path folder(out);
    for (const std::string& d : folders) {
      std::error_code ec;
      if (fs::equivalent(folder, d, ec)) {
        std::cerr << "uavcov sweep merge: --out " << out << " is one of the shards' folders; give another\n";
        return kExitUsage;
      }
    }
    fs::create_directories(folder);
    write_text(folder / "sweep.csv", csv_text);
    write_text(folder / "sweep.json", sweep_manifest_json(merged));
    const std::size_t failed = report_failures(runs);
    print_sweep_table(std::cout, merged.axes, runs);
    double slowest = 0.0, sum = 0.0;
    for (const SweepManifest::ShardTiming& t : merged.timings) {
      slowest = std::max(slowest, t.wall_s);
      sum += t.wall_s;
      if (!quiet) {
        std::cout << "  shard " << t.index << "/" << shards.front().shard.count << ": " << t.runs
                  << " runs in " << fixed(t.wall_s, 2) << " s on " << t.threads << " thread"
                  << (t.threads > 1 ? "s" : "") << " (" << fixed(t.missions_per_s, 1)
                  << " missions/s)" << (t.host.empty() ? "" : " on " + t.host) << "\n";
      }
    }
    std::cout << "  " << runs.size() << " runs from " << merged.timings.size() << " shard"
              << (merged.timings.size() > 1 ? "s" : "") << ", " << rate(static_cast<double>(runs.size()), sum)
              << " missions/s of shard time (slowest shard " << fixed(slowest, 2)
              << " s); csv: " << (folder / "sweep.csv").string() << "\n";
    if (!no_plot) {
      run_plot_script({"sweep", "--out", (folder / "sweep").string(), (folder / "sweep.csv").string()});
      if (!quiet) std::cout << "  plot: " << (folder / "sweep.png").string() << "\n";
    }
    return failed ? kExitFailure : kExitOk;
  } catch (const SweepMergeError& e) {
    std::cerr << "uavcov sweep merge: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov sweep merge: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  if (!args.empty() && args.front() == "merge") return merge_command({args.begin() + 1, args.end()});
  std::string scenario_file;
  std::vector<std::string> sets;
  std::string seeds_text = "10";
  options::Unsigned jobs{default_threads()};
  std::string out, shard_text;
  bool quiet = false, no_plot = false, keep_runs = false;
  po::options_description options(
      "uavcov sweep SCENARIO --set key=FIRST:LAST:STEP [--set ...] [options]\n"
      "uavcov sweep merge DIR... [options]");
  options.add_options()
      ("help,h", "show this help")
      ("scenario", po::value(&scenario_file), "scenario YAML file")
      ("set", po::value(&sets)->composing(),
       "key=FIRST:LAST:STEP (inclusive), key=a,b,c, or key=value (fixed); repeatable, the "
       "sweep is the cartesian product")
      ("seeds", po::value(&seeds_text),
       "N: seeds 1..N for every combination (default 10); FIRST:LAST: seeds FIRST..LAST "
       "(held-out seeds, e.g. 11:30)")
      ("jobs,j", po::value(&jobs)->notifier(options::count_in("--jobs", 1, options::kMaxJobs)),
       "worker threads (default: the number of cores)")
      ("shard", po::value(&shard_text),
       "I/N: run only shard I of N (runs I, I+N, I+2N, ... of the grid), for `uavcov sweep merge`")
      ("out", po::value(&out),
       "output folder (default: sweeps/<scenario>-<first key>, and shard-I-of-N in it with --shard)")
      ("keep-runs", po::bool_switch(&keep_runs), "also write every run's report folder under OUT/runs")
      ("no-plots", po::bool_switch(&no_plot), "write the CSV only")
      ("quiet,q", po::bool_switch(&quiet), "no progress, only the summary");
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options
              << "\nWrites OUT/sweep.csv (one row per run), OUT/sweep.json (the sweep and its "
                 "missions per second)\nand OUT/sweep.{png,svg} (tau against the first swept key).\n"
                 "Example: uavcov sweep scenarios/fig9.yaml --set uav.vmax=0.5:2.0:0.25 --seeds 10\n"
                 "Across machines: uavcov sweep ... --shard 3/8 --out s3 on each, then uavcov sweep "
                 "merge s1 ... s8 --out all\n";
    return kExitOk;
  }
  if (scenario_file.empty()) {
    std::cerr << "uavcov sweep: give a scenario file (e.g. scenarios/fig9.yaml)\n";
    return kExitUsage;
  }
  std::vector<SweepAxis> axes;
  std::vector<std::string> fixed_overrides;
  SweepShard shard;
  SeedRange seeds;
  try {
    seeds = parse_sweep_seeds(seeds_text, options::kMaxSeeds);
    for (const std::string& s : sets) {
      SweepAxis axis = parse_sweep_axis(s);
      refuse_seed_override(axis.key);
      if (axis.values.size() == 1) {
        fixed_overrides.push_back(axis.key + "=" + axis.values.front());
      } else {
        axes.push_back(std::move(axis));
      }
    }
    if (!shard_text.empty()) shard = parse_sweep_shard(shard_text);
  } catch (const SweepSyntaxError& e) {
    std::cerr << "uavcov sweep: " << e.what() << "\n";
    return kExitUsage;
  }
  if (axes.empty()) {
    std::cerr << "uavcov sweep: nothing to sweep: give at least one --set key=FIRST:LAST:STEP or "
                 "key=a,b\n";
    return kExitUsage;
  }
  try {
    if (out.empty()) {
      out = "sweeps/" + fs::path(scenario_file).stem().string() + "-" + axes.front().key;
      if (!shard.whole()) {
        out += "/shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
      }
    }
    const fs::path folder(out);
    const fs::path csv = folder / "sweep.csv";
    // A shard's plot would show part of the grid: the merge draws the whole one.
    std::optional<PlotScript> plot;
    if (!no_plot && shard.whole()) plot.emplace(std::vector<std::string>{"sweep", "--out", (folder / "sweep").string(), csv.string()});
    SweepManifest manifest;
    manifest.scenario = scenario_file;
    manifest.fixed_overrides = fixed_overrides;
    manifest.axes = axes;
    manifest.seeds = seeds;
    manifest.shard = shard;
    manifest.grid_runs = sweep_points(axes, seeds).size();
    const auto start = std::chrono::steady_clock::now();
    BatchProgressDisplay progress("sweep", quiet);
    const std::vector<SweepRun> runs = run_sweep(scenario_file, fixed_overrides, axes, seeds,
                                                 static_cast<unsigned>(jobs.value), std::ref(progress),
                                                 keep_runs ? folder / "runs" : "", shard);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double per_s = wall > 0.0 ? static_cast<double>(runs.size()) / wall : 0.0;
    manifest.scenario_digest = file_digest(scenario_file);  // read, and so valid, by now
    manifest.timings.push_back({shard.index, runs.size(), wall, static_cast<unsigned>(jobs.value), per_s, host_name()});
    fs::create_directories(folder);
    write_text(csv, sweep_csv(axes, runs));
    write_text(folder / "sweep.json", sweep_manifest_json(manifest));
    const std::size_t failed = report_failures(runs);
    print_sweep_table(std::cout, axes, runs);
    std::cout << "  " << runs.size() << " runs";
    if (!shard.whole()) {
      std::cout << " (shard " << shard.index << "/" << shard.count << " of " << manifest.grid_runs << ")";
    }
    std::cout << " in " << fixed(wall, 2) << " s on " << jobs.value << " thread" << (jobs.value > 1 ? "s" : "")
              << ", " << fixed(per_s, 1) << " missions/s; csv: " << csv.string() << "\n";
    if (plot) {
      plot->run();
      if (!quiet) std::cout << "  plot: " << (folder / "sweep.png").string() << "\n";
    }
    return failed ? kExitFailure : kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov sweep: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
