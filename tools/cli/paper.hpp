#pragma once
// `uavcov paper`: every deterministic table of docs/results.md from the shipped scenarios. The
// missions of figures 6-12 (figures.hpp) and of the other sections (terrain, elevation file,
// unknown paths, our planner on seeds 1-10 and held-out 11-20) run in one batch; the tables are
// generated blocks of the document (generated_blocks.hpp), so a regeneration rewrites whole
// tables.
#include "batch_runner.hpp"
#include "figures.hpp"
#include "generated_blocks.hpp"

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

// The ids of the blocks paper_blocks makes, in its order.
const std::vector<std::string>& paper_block_ids();

// The blocks, in the order they appear in docs/results.md.
// @throws std::runtime_error when a result the tables need is missing.
std::vector<GeneratedBlock> paper_blocks(const PaperResults& results);

}  // namespace uavcov::tools
