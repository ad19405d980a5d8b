#include "algorithm_registry.hpp"

#include "rollout_planner.hpp"
#include "team_partition.hpp"

#include <array>

namespace uavcov {

namespace {

constexpr std::array<AlgorithmEntry, enum_count<Algorithm>()> kAlgorithms = {{
    {Algorithm::single_uav,
     [](const SelectionContext& c) { return select_largest_gamma(c.problem); }, nullptr},
    {Algorithm::gamma_matrix,
     [](const SelectionContext& c) { return select_gamma_matrix(c.problem); }, nullptr},
    {Algorithm::voronoi, [](const SelectionContext& c) { return select_voronoi(c.problem); },
     nullptr},
    {Algorithm::coverage_path, nullptr, nullptr},
    {Algorithm::rollout,
     [](const SelectionContext& c) {
       const RolloutProblem p = make_rollout_problem(c.scenario, c.belief, c.own, c.team,
                                                     c.problem, c.time, c.vmax, c.umax);
       // Until a proposer's split is heard, a split of its own.
       return c.partition.empty() ? select_rollout(p)
                                  : select_rollout(p, partition_rows(c.partition, p));
     },
     rollout_aim},
}};

constexpr bool rows_in_order() {
  for (std::size_t i = 0; i < kAlgorithms.size(); ++i) {
    if (static_cast<std::size_t>(kAlgorithms[i].algorithm) != i) return false;
  }
  return true;
}
static_assert(rows_in_order(), "one row per algorithm, in the order of the enumeration");

}  // namespace

const AlgorithmEntry& algorithm_entry(Algorithm algorithm) {
  return kAlgorithms[static_cast<std::size_t>(algorithm)];
}

}  // namespace uavcov
