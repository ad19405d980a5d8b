#pragma once
// Which pursuit-target selection each algorithm of the scenario runs: one row per algorithm, so
// that a new one is its own file and a row here (and its name's row in model/scenario.hpp).
#include "belief.hpp"
#include "messages.hpp"
#include "pursuit_selection.hpp"
#include "scenario.hpp"

#include <vector>

namespace uavcov {

// Everything a selection may look at, as a UAV has it when its pursuit target was surveyed.
struct SelectionContext {
  const Scenario& scenario;
  const Belief& belief;
  const UavState& own;
  const std::vector<UavState>& team;  // the teammates' latest states (and maybe our own)
  const SelectionProblem& problem;    // the paper's view: positions, gammas, commitments
  double time;                        // s
  double vmax;                        // this UAV's limits, m/s and rad/s
  double umax;
  // The split of the targets the team agreed on (rollout, team_partition.hpp): owner ids in
  // target order; empty while none was heard.
  const std::vector<UavId>& partition;
};

using SelectFunction = TargetId (*)(const SelectionContext&);
// Where to steer for the pursuit target at `index` of the belief.
using AimFunction = Vec2 (*)(const Scenario& scenario, const Belief& belief, std::size_t index,
                             const UavState& own, double time, double vmax, double umax);

struct AlgorithmEntry {
  Algorithm algorithm;
  SelectFunction select;  // null: the algorithm picks no targets (the coverage baseline)
  AimFunction aim;        // null: the target's predicted position now (the paper's guidance)
};

// @pre `algorithm` is a value of the enumeration.
const AlgorithmEntry& algorithm_entry(Algorithm algorithm);

}  // namespace uavcov
