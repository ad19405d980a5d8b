// uavcov paper: regenerates every deterministic table of docs/results.md (paper.hpp) and, unless
// told not to, the figures 6-12 with their pages (figures.hpp), in one batch on every core.
#include "commands.hpp"
#include "figures.hpp"
#include "paper.hpp"
#include "plot_script.hpp"
#include "report_files.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

#ifndef UAVCOV_SOURCE_DIR
#define UAVCOV_SOURCE_DIR "."
#endif

namespace uavcov::tools {

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}


// Jobs of several sources in one list, and where each source's results are.
class JobList {
 public:
  std::size_t add(const std::vector<BatchJob>& more) {
    const std::size_t at = jobs_.size();
    jobs_.insert(jobs_.end(), more.begin(), more.end());
    return at;
  }
  const std::vector<BatchJob>& jobs() const { return jobs_; }

 private:
  std::vector<BatchJob> jobs_;
};

std::vector<BatchResult> take(std::vector<BatchResult>& results, std::size_t at,
                              std::size_t count) {
  return {std::make_move_iterator(results.begin() + static_cast<long>(at)),
          std::make_move_iterator(results.begin() + static_cast<long>(at + count))};
}

std::vector<BatchJob> experiment_jobs(const PaperExperiment& e, const fs::path& scenario_dir) {
  const fs::path file = scenario_dir / e.scenario;
  if (!fs::is_regular_file(file))
    throw std::runtime_error("scenario " + file.string() + " does not exist");
  std::vector<BatchJob> jobs;
  for (std::uint64_t s = e.first_seed; s <= e.last_seed; ++s) {
    std::vector<std::string> o = e.overrides;
    o.push_back("seed=" + std::to_string(s));
    jobs.push_back({load_scenario_file(file.string(), o), {}});
  }
  return jobs;
}

}  // namespace

int paper_command(const std::vector<std::string>& args) {
  std::string out = "paper", scenario_dir, results_doc;
  unsigned threads = default_threads();
  bool no_plots = false, update = false, quiet = false;
  po::options_description options("uavcov paper [options]");
  options.add_options()("help,h", "show this help")("out", po::value(&out),
                                                    "output folder (default: paper)")(
      "results", po::value(&results_doc),
      "the Markdown document whose generated blocks to fill (default: the source tree's "
      "docs/results.md)")("update", po::bool_switch(&update),
                          "rewrite the --results document in place")(
      "no-plots", po::bool_switch(&no_plots), "tables only: no figures, pages or run folders")(
      "jobs,j", po::value(&threads), "worker threads (default: the number of cores)")(
      "scenarios", po::value(&scenario_dir),
      "folder of the shipped scenarios (default: $UAVCOV_SCENARIOS, else the source tree's)")(
      "quiet,q", po::bool_switch(&quiet), "no progress, only the summary");
  bool help = false;
  if (!parse_command_line(args, options, nullptr, &help)) return kExitUsage;
  if (help) {
    std::cout << options << R"(
Runs every mission behind docs/results.md in process (figures 6-12 with seeds 1-10, the terrain
and elevation-file tables, the unknown-path tables, the planner tables on seeds 1-10 and held-out
11-20) and writes:
  OUT/tables/ID.md   each generated table block
  OUT/results.md     the --results document with its blocks replaced (diff it against the original)
  OUT/figN/          unless --no-plots: what `uavcov figure N` writes
With --update the --results document itself is rewritten.
)";
    return kExitOk;
  }
  if (threads < 1) {
    std::cerr << "uavcov paper: --jobs must be at least 1\n";
    return kExitUsage;
  }
  const fs::path doc = results_doc.empty() ? fs::path(UAVCOV_SOURCE_DIR) / "docs" / "results.md"
                                           : fs::path(results_doc);
  try {
    const auto start = std::chrono::steady_clock::now();
    // Checked first: a document whose markers are broken must not cost a batch of missions.
    const std::string document = read_text(doc);
    FigureRequest request;
    request.scenario_dir = scenario_dir.empty() ? default_scenario_dir() : fs::path(scenario_dir);
    request.plots = !no_plots;
    request.quiet = quiet;

    // Checked before any mission runs: the markers of every block, in pairs.
    std::vector<GeneratedBlock> placeholders;
    for (const std::string& id : paper_block_ids()) placeholders.push_back({id, ""});
    replace_generated_blocks(document, doc.string(), placeholders);

    // One batch, the dearest missions first (paper_experiments), the figures' last.
    JobList list;
    std::vector<std::size_t> experiment_at;
    for (const PaperExperiment& e : paper_experiments()) {
      experiment_at.push_back(list.add(experiment_jobs(e, request.scenario_dir)));
    }
    const fs::path fig11 = request.scenario_dir / "fig11.yaml";
    const SweepPlan fig11_vmax = plan_sweep(fig11.string(), {}, {parse_sweep_axis(kVmaxRange)}, 10);
    const SweepPlan fig11_umax = plan_sweep(fig11.string(), {}, {parse_sweep_axis(kUmaxRange)}, 10);
    const std::size_t vmax_at = list.add(fig11_vmax.jobs);
    const std::size_t umax_at = list.add(fig11_umax.jobs);
    std::vector<FigurePlan> plans;
    std::vector<std::size_t> figure_at;
    for (const FigureSpec& f : paper_figures()) {
      request.out = fs::path(out) / ("fig" + std::to_string(f.number));
      plans.push_back(plan_figure(f, request));
      figure_at.push_back(list.add(plans.back().jobs));
    }

    BatchProgressDisplay progress("paper", quiet);
    std::vector<BatchResult> results = run_batch(list.jobs(), threads, std::ref(progress));
    for (const BatchResult& r : results) {
      if (!r.error.empty()) throw std::runtime_error("a run failed: " + r.error);
    }
    const double missions_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    PaperResults paper;
    for (std::size_t i = 0; i < plans.size(); ++i) {
      request.out = fs::path(out) / ("fig" + std::to_string(plans[i].spec->number));
      paper.figures[plans[i].spec->number] =
          finish_figure(plans[i], request, take(results, figure_at[i], plans[i].jobs.size()));
    }
    paper.fig11_vmax = sweep_runs(fig11_vmax, take(results, vmax_at, fig11_vmax.jobs.size()));
    paper.fig11_umax = sweep_runs(fig11_umax, take(results, umax_at, fig11_umax.jobs.size()));
    for (std::size_t i = 0; i < paper_experiments().size(); ++i) {
      const PaperExperiment& e = paper_experiments()[i];
      paper.runs[e.key] = take(results, experiment_at[i], e.last_seed - e.first_seed + 1);
    }

    const std::vector<GeneratedBlock> blocks = paper_blocks(paper);
    fs::create_directories(fs::path(out) / "tables");
    for (const GeneratedBlock& b : blocks)
      write_file_atomically(fs::path(out) / "tables" / (b.id + ".md"), b.markdown);
    const std::string regenerated = replace_generated_blocks(document, doc.string(), blocks);
    write_file_atomically(fs::path(out) / "results.md", regenerated);
    if (update && regenerated != document) write_file_atomically(doc, regenerated);

    const double total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "uavcov paper: " << list.jobs().size() << " missions in " << fixed(missions_s, 1)
              << " s on " << threads << " thread" << (threads > 1 ? "s" : "") << ", "
              << fixed(total_s, 1) << " s in all; " << blocks.size() << " tables in "
              << (fs::path(out) / "tables").string() << "\n";
    if (regenerated == document) {
      std::cout << "  " << doc.string() << ": every table is as generated\n";
    } else if (update) {
      std::cout << "  " << doc.string() << ": tables rewritten\n";
    } else {
      std::cout << "  " << doc.string() << ": tables differ; diff -u " << doc.string() << " "
                << (fs::path(out) / "results.md").string() << " (--update rewrites them)\n";
    }
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const GeneratedBlockError& e) {
    std::cerr << "uavcov paper: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov paper: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
