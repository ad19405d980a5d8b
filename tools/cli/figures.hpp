#pragma once
// The paper's figures 6 to 12 from the shipped scenarios, in two steps so that several figures
// (and `uavcov paper`'s other tables) can share one batch of in-process missions: plan_figure
// lists a figure's missions, finish_figure turns their results into the figure's CSVs, plot and
// page. `uavcov figure N` runs one figure; `uavcov paper` runs them all.
#include "batch_runner.hpp"
#include "plot_script.hpp"
#include "sweep.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::tools {

enum class FigureKind { snapshots, coverage_path, tau_against_limits };

struct FigureSpec {
  int number;
  const char* scenario;  // file in the scenario folder
  FigureKind kind;
  const char* title;
  const char* paper;     // what the paper reports, for the page and docs/results.md
};

// Figures 6 ... 12, in order.
const std::vector<FigureSpec>& paper_figures();
// nullptr when the paper has no such figure in section 5.
const FigureSpec* find_figure(int number);

// The sweeps of figure 12: Vmax as in the paper, Umax around the paper's 0.2 rad/s.
inline constexpr const char* kVmaxRange = "uav.vmax=0.5:2.0:0.25";
inline constexpr const char* kUmaxRange = "uav.umax=0.1:0.5:0.05";

struct FigureRequest {
  std::filesystem::path out;
  std::uint64_t seeds = 10;
  std::optional<double> duration;
  std::vector<std::string> overrides;
  std::filesystem::path scenario_dir;
  // With plots, every run writes its report folder under out/ and the figure and its page are
  // drawn; without, only the CSVs are written.
  bool plots = true;
  bool quiet = false;
};

// $UAVCOV_SCENARIOS, else <prefix>/share/uavcov/scenarios beside an installed binary, else the
// source tree's scenarios/.
std::filesystem::path default_scenario_dir();

// The overrides every run of the request gets (--set, and --duration).
std::vector<std::string> run_overrides(const FigureRequest& request);

// A scenario file the figures or tables need is not in the scenario folder.
class MissingScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `name` in the request's scenario folder. @throws MissingScenarioError
std::filesystem::path scenario_file(const FigureRequest& request, const std::string& name);

// The missions of a figure, not yet run.
struct FigurePlan {
  const FigureSpec* spec = nullptr;
  std::vector<BatchJob> jobs;
  std::size_t first_part = 0;  // figure 7: the coverage path's jobs; figure 12: the Vmax sweep's
  SweepPlan vmax, umax;        // figure 12
  std::vector<std::string> plot_args;  // the plotting script's arguments for this figure
};

// @throws ScenarioError for a scenario that does not validate; MissingScenarioError.
FigurePlan plan_figure(const FigureSpec& figure, const FigureRequest& request);

struct FigureResults {
  std::vector<BatchResult> runs;      // figures 6-11: seeds 1..N (figure 7: the coverage path)
  std::vector<BatchResult> baseline;  // figure 7: Algorithm 1 (figure 6's scenario)
  std::vector<SweepRun> vmax, umax;   // figure 12
};

// Splits the results of plan.jobs (in job order), writes the figure's CSVs, and with plots its
// figure and page; prints the figure's summary lines unless quiet. `plot`: the script already
// started with plan.plot_args (so that matplotlib loads while the missions fly); without it the
// script is started here.
// @throws std::runtime_error when a run failed or a file cannot be written; PlotError.
FigureResults finish_figure(const FigurePlan& plan, const FigureRequest& request,
                            std::vector<BatchResult> results, PlotScript* plot = nullptr);

double median_of(std::vector<double> values);

struct TauSummary {
  double median = 0.0, min = 0.0, max = 0.0;
};
TauSummary summarise(const std::vector<BatchResult>& results);
TauSummary summarise(const std::vector<double>& taus);
// Largest minus smallest median tau over the values of a one-axis sweep.
double median_tau_spread(const std::vector<SweepRun>& runs);

}  // namespace uavcov::tools
