#pragma once
// `uavcov paper`: every deterministic table of docs/results.md from the shipped scenarios. The
// missions of figures 6-12 (figures.hpp) and of the other sections (terrain, elevation file,
// unknown paths, our planner on seeds 1-10 and held-out 11-20) run in one batch; the tables are
// Markdown blocks that replace what stands between the document's markers
//   <!-- BEGIN uavcov paper: ID -->  ...  <!-- END uavcov paper: ID -->
// so that a table is never typed by hand, and a regeneration rewrites whole tables.
#include "batch_runner.hpp"
#include "figures.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::tools {

// The missions of one section besides the figures: one scenario with fixed overrides, a range
// of seeds.
struct PaperExperiment {
  std::string key;
  std::string scenario;  // file in the scenario folder
  std::vector<std::string> overrides;
  std::uint64_t first_seed = 1;
  std::uint64_t last_seed = 10;
};
const std::vector<PaperExperiment>& paper_experiments();

// Everything the tables are made of.
struct PaperResults {
  std::map<int, FigureResults> figures;                      // 6 ... 12
  std::map<std::string, std::vector<BatchResult>> runs;      // by experiment key, seed order
  std::vector<SweepRun> fig11_vmax, fig11_umax;              // figure 12's sweeps on fig11.yaml
};

struct GeneratedBlock {
  std::string id;
  std::string markdown;  // ends with a newline
};

// The ids of the blocks paper_blocks makes, in its order.
const std::vector<std::string>& paper_block_ids();

// The blocks, in the order they appear in docs/results.md.
// @throws std::runtime_error when a result the tables need is missing.
std::vector<GeneratedBlock> paper_blocks(const PaperResults& results);

class GeneratedBlockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `document` with the text between each pair of markers replaced by the block of that id.
// Every block must have its markers, and every marker pair a block; markers must pair up.
// @throws GeneratedBlockError naming the document's line.
std::string replace_generated_blocks(const std::string& document, const std::string& document_name,
                                     const std::vector<GeneratedBlock>& blocks);

}  // namespace uavcov::tools
