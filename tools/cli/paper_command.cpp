// uavcov paper: regenerates every deterministic table of docs/results.md (paper.hpp) and, unless
// told not to, the figures 6-12 with their pages (figures.hpp), in one batch on every core.
#include "checked_options.hpp"
#include "commands.hpp"
#include "figures.hpp"
#include "paper.hpp"
#include "report_files.hpp"
#include "resources.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace uavcov::tools {

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Moves results [at, at + count) out of the batch's results.
std::vector<BatchResult> take(std::vector<BatchResult>& results, std::size_t at,
                              std::size_t count) {
  return {std::make_move_iterator(results.begin() + static_cast<long>(at)),
          std::make_move_iterator(results.begin() + static_cast<long>(at + count))};
}

std::vector<BatchJob> experiment_jobs(const PaperExperiment& e, const FigureRequest& request) {
  const fs::path file = scenario_file(request, e.scenario);
  std::vector<BatchJob> jobs;
  for (std::uint64_t s = e.first_seed; s <= e.last_seed; ++s) {
    std::vector<std::string> o = e.overrides;
    o.push_back("seed=" + std::to_string(s));
    jobs.push_back({load_scenario_file(file.string(), o), {}});
  }
  return jobs;
}

// Every mission behind the tables, in one list, and where each source's results lie in it.
class PaperBatch {
 public:
  // The dearest missions first (paper_experiments), the figures' last: a long mission handed
  // out last would leave the other cores idle.
  PaperBatch(FigureRequest request, const fs::path& out) : request_(std::move(request)), out_(out) {
    for (const PaperExperiment& e : paper_experiments()) {
      experiment_at_.push_back(add(experiment_jobs(e, request_)));
    }
    const std::string fig11 = scenario_file(request_, "fig11.yaml").string();
    fig11_vmax_ = plan_sweep(fig11, {}, {parse_sweep_axis(kVmaxRange)}, {1, 10});
    fig11_umax_ = plan_sweep(fig11, {}, {parse_sweep_axis(kUmaxRange)}, {1, 10});
    vmax_at_ = add(fig11_vmax_.jobs);
    umax_at_ = add(fig11_umax_.jobs);
    for (const FigureSpec& f : paper_figures()) {
      plans_.push_back(plan_figure(f, figure_request(f.number)));
      figure_at_.push_back(add(plans_.back().jobs));
    }
  }

  std::size_t missions() const { return jobs_.size(); }

  // Runs every mission, then finishes each figure (its CSVs, and with plots its figure and page).
  // @throws std::runtime_error when a mission failed.
  PaperResults run(unsigned threads) {
    BatchProgressDisplay progress("paper", request_.quiet);
    std::vector<BatchResult> results = run_batch(jobs_, threads, std::ref(progress));
    for (const BatchResult& r : results) {
      if (!r.error.empty()) throw std::runtime_error("a run failed: " + r.error);
    }
    PaperResults paper;
    for (std::size_t i = 0; i < plans_.size(); ++i) {
      const int number = plans_[i].spec->number;
      paper.figures[number] = finish_figure(plans_[i], figure_request(number),
                                            take(results, figure_at_[i], plans_[i].jobs.size()));
    }
    paper.fig11_vmax = sweep_runs(fig11_vmax_, take(results, vmax_at_, fig11_vmax_.jobs.size()));
    paper.fig11_umax = sweep_runs(fig11_umax_, take(results, umax_at_, fig11_umax_.jobs.size()));
    for (std::size_t i = 0; i < paper_experiments().size(); ++i) {
      const PaperExperiment& e = paper_experiments()[i];
      paper.runs[e.key] = take(results, experiment_at_[i], e.last_seed - e.first_seed + 1);
    }
    return paper;
  }

 private:
  std::size_t add(const std::vector<BatchJob>& more) {
    const std::size_t at = jobs_.size();
    jobs_.insert(jobs_.end(), more.begin(), more.end());
    return at;
  }

  FigureRequest figure_request(int number) const {
    FigureRequest r = request_;
    r.out = out_ / ("fig" + std::to_string(number));
    return r;
  }

  FigureRequest request_;
  fs::path out_;
  std::vector<BatchJob> jobs_;
  std::vector<std::size_t> experiment_at_, figure_at_;
  SweepPlan fig11_vmax_, fig11_umax_;
  std::size_t vmax_at_ = 0, umax_at_ = 0;
  std::vector<FigurePlan> plans_;
};

struct PaperRequest {
  fs::path out = "paper";
  fs::path doc;  // the document whose blocks are generated
  FigureRequest figures;
  unsigned threads = default_threads();
  bool update = false;
};

// The request, or the exit code when there is nothing to run (help, bad usage).
std::optional<int> parse_request(const std::vector<std::string>& args, PaperRequest& r) {
  std::string out = r.out.string(), scenario_dir, results_doc;
  bool no_plots = false;
  po::options_description options("uavcov paper [options]");
  // clang-format off
  options.add_options()
      ("help,h", "show this help")
      ("out", po::value(&out), "output folder (default: paper)")
      ("results", po::value(&results_doc),
       "the Markdown document whose generated blocks to fill (default: docs/results.md, from "
       "the clone's top folder)")
      ("update", po::bool_switch(&r.update), "rewrite the --results document in place")
      ("no-plots", po::bool_switch(&no_plots), "tables only: no figures, pages or run folders")
      ("jobs,j",
       po::value<options::Unsigned>()->notifier(
           [&r, check = options::count_in("--jobs", 1, options::kMaxJobs)](const options::Unsigned& n) {
             check(n);
             r.threads = static_cast<unsigned>(n.value);
           }),
       "worker threads (default: the number of cores)")
      ("scenarios", po::value(&scenario_dir),
       "folder of the shipped scenarios (default: $UAVCOV_SCENARIOS, else the shipped ones in "
       "share/uavcov/scenarios beside uavcov's bin/)")
      ("quiet,q", po::bool_switch(&r.figures.quiet), "no progress, only the summary");
  // clang-format on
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
  if (r.threads < 1) {
    std::cerr << "uavcov paper: --jobs must be at least 1\n";
    return kExitUsage;
  }
  r.out = out;
  // Not a path compiled in: an installed uavcov must not point into the tree it was built from.
  r.doc = results_doc.empty() ? fs::path("docs") / "results.md" : fs::path(results_doc);
  if (!fs::is_regular_file(r.doc)) {
    std::cerr << "uavcov paper: " << r.doc.string()
              << " does not exist (--results names the document whose tables to generate)\n";
    return kExitUsage;
  }
  try {
    r.figures.scenario_dir = scenario_dir.empty() ? default_scenario_dir() : fs::path(scenario_dir);
  } catch (const ResourceError& e) {
    std::cerr << "uavcov paper: scenarios: " << e.what() << "; or pass --scenarios DIR\n";
    return kExitUsage;
  }
  r.figures.plots = !no_plots;
  return std::nullopt;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int paper_command(const std::vector<std::string>& args) {
  PaperRequest r;
  if (const auto done = parse_request(args, r)) return *done;
  try {
    const auto start = std::chrono::steady_clock::now();
    // Checked before any mission runs: a document whose markers are broken must not cost a
    // batch of missions.
    const std::string document = read_text(r.doc);
    std::vector<GeneratedBlock> placeholders;
    for (const std::string& id : paper_block_ids()) placeholders.push_back({id, ""});
    replace_generated_blocks(document, r.doc.string(), placeholders);

    PaperBatch batch(r.figures, r.out);
    const PaperResults results = batch.run(r.threads);
    const double missions_s = seconds_since(start);

    const std::vector<GeneratedBlock> blocks = paper_blocks(results);
    fs::create_directories(r.out / "tables");
    for (const GeneratedBlock& b : blocks) {
      write_file_atomically(r.out / "tables" / (b.id + ".md"), b.markdown);
    }
    const std::string regenerated = replace_generated_blocks(document, r.doc.string(), blocks);
    write_file_atomically(r.out / "results.md", regenerated);
    if (r.update && regenerated != document) write_file_atomically(r.doc, regenerated);

    std::cout << "uavcov paper: " << batch.missions() << " missions in " << fixed(missions_s, 1)
              << " s on " << r.threads << " thread" << (r.threads > 1 ? "s" : "") << ", "
              << fixed(seconds_since(start), 1) << " s in all; " << blocks.size() << " tables in "
              << (r.out / "tables").string() << "\n  " << r.doc.string() << ": ";
    if (regenerated == document) {
      std::cout << "every table is as generated\n";
    } else if (r.update) {
      std::cout << "tables rewritten\n";
    } else {
      std::cout << "tables differ; diff -u " << r.doc.string() << " "
                << (r.out / "results.md").string() << " (--update rewrites them)\n";
    }
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const MissingScenarioError& e) {
    std::cerr << "uavcov paper: " << e.what() << "\n";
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
