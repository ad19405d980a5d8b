#pragma once
// The rollout planner (`algorithm: rollout`), ours, not the paper's. Algorithm 3 ranks targets
// by gamma = beta / d now, inside the Voronoi cell; what sets tau is how old each target is when
// somebody next gets to it. So (1) the targets are split among the UAVs by a balanced partition
// (the tour each UAV must fly, not only who is nearest), and (2) each candidate of the own part
// is scored by playing the whole team forward: every UAV flies (unicycle with Vmax and Umax,
// backing up as the guidance law does) to the intercept point of its target's predicted path,
// teammates first finish the target they are committed to, then each UAV takes the target of
// its part of the largest age on arrival per second of flight, and targets flown over count as
// seen. The
// candidate whose played-out future leaves the smallest worst age wins, and the UAV steers at
// its intercept point. Every UAV computes this from the shared states: no extra messages, and
// deterministic (no clock, no randomness). Pure functions, as pursuit_selection.hpp.
#include "belief.hpp"
#include "messages.hpp"
#include "pursuit_selection.hpp"
#include "types.hpp"

#include <functional>
#include <limits>
#include <vector>

namespace uavcov {

struct RolloutLimits {
  double vmax = 1.0;      // m/s
  double umax = 0.2;      // rad/s
  double reach = 18.0;    // m: a target counts as seen within this horizontal distance
  double horizon = 75.0;  // s: how far ahead the team is played
};

struct RolloutUav {
  UavId id = 0;
  Vec2 position = Vec2::Zero();
  Vec2 heading{1.0, 0.0};  // unit
  // As UavView::committed: the teammate's unsurveyed pursuit target, ignored for the self.
  TargetId committed = kNoTarget;
};

struct RolloutTarget {
  TargetId id = 0;
  double last_seen = 0.0;  // s
  // False while in view: as TargetView::eligible.
  bool eligible = true;
  std::function<Vec2(double)> predict;  // predicted position at a time
  // How fast `predict` can move, m/s (an upper bound): lets the played-out future skip the
  // checks of a target far from a flight. Infinite: no bound known, every check made.
  double max_speed = std::numeric_limits<double>::infinity();
};

struct RolloutProblem {
  UavId self = 0;
  double time = 0.0;  // now, s
  RolloutLimits limits;
  std::vector<RolloutUav> uavs;  // every live UAV, the selecting one included, sorted by id
  std::vector<RolloutTarget> targets;
};

struct Intercept {
  double time = 0.0;            // when the target comes within reach, s
  Vec2 point = Vec2::Zero();    // where the target is predicted then
};

// Earliest time a UAV at `position` with unit `heading` can have `predict`'s target within
// `limits.reach`: the turn the guidance law needs (at most a right angle, as it may back up),
// flown at Vmax on the Umax circle, then a straight line.
Intercept intercept(const Vec2& position, const Vec2& heading,
                    const std::function<Vec2(double)>& predict, double now,
                    const RolloutLimits& limits);

// The worst age (s) any target reaches in the played-out future when the self first pursues
// `first` (an id of problem.targets), plus a small share of the mean age, which separates
// candidates whose worst target nobody can help. With a `partition` (rows of problem.uavs per
// target, as balanced_partition), each played UAV that owns targets chooses among its own, as
// the real teammates do; playing them free of their parts made team4 14 s worse.
double rollout_cost(const RolloutProblem& problem, TargetId first,
                    const std::vector<int>& partition = {});

// Row of problem.uavs that owns each target: from the Voronoi cells (20), single moves of a
// target to another UAV while they lower the largest per-UAV cost (then the total), the cost
// being the shortest closed tour of the UAV's targets (each leg shortened by 0.3 of both
// footprints; two UAVs: 0.8) plus its way into them (two UAVs: 0.7 of it, at the targets.
// positions 10 s ahead), and at least, for each of its targets out of view for over 55 s, the
// target's age now plus the UAV's direct flight into its footprint (an old target goes to the
// UAV that reaches it first).
// Two targets far apart in one Voronoi cell (one UAV shuttling 80 m while its teammate circles
// three close ones) is what sets Algorithm 3's worst gaps.
std::vector<int> balanced_partition(const RolloutProblem& problem);

// The tolerance of balanced_partition's comparisons: only rounding.
inline constexpr double kPartitionTolerance = 1e-9;

struct ScoredPartition {
  std::vector<int> owner;     // row of problem.uavs per target
  std::vector<double> costs;  // the per-UAV costs, largest first
};

// The search of balanced_partition from `start` (rows per target; empty or with a row out of
// range: the Voronoi cells), taking a move only when it lowers the sorted costs by more than
// `tolerance` at the first rank where they differ by more than it. It rules out most moves by
// lower bounds of the receiving UAV's cost before computing its tour; with `bounds` false it
// computes every one: the same result, slower (what the tests compare against).
ScoredPartition search_partition(const RolloutProblem& problem, const std::vector<int>& start,
                                 double tolerance, bool bounds = true);

// search_partition from each of `starts` in turn, sharing the work they have in common (the
// targets' positions, the ways in, each set's tour): the same results, cheaper than one call
// per start.
std::vector<ScoredPartition> search_partitions(const RolloutProblem& problem,
                                               const std::vector<std::vector<int>>& starts,
                                               double tolerance);

// Whether a's sorted costs are lower than b's by more than `margin` at the first rank where they
// differ by more than it.
bool better_partition(const ScoredPartition& a, const ScoredPartition& b, double margin);

// Among the eligible targets of the own part of balanced_partition that no teammate is committed
// to, the one of the smallest rollout_cost (ties to the smaller id). When the own part has none
// because its targets are in view, kNoTarget: the UAV stays over them. When the own part has
// none for another reason, the same choice among all free targets; kNoTarget when none is free.
TargetId select_rollout(const RolloutProblem& problem);
// The same inside a given partition (rows of problem.uavs per target, -1: nobody's), as the team
// agreed on it (team_partition.hpp); one of another length than the targets gives nobody any.
TargetId select_rollout(const RolloutProblem& problem, const std::vector<int>& partition);

// The planner's limits for a UAV of the scenario with limits vmax and umax.
RolloutLimits rollout_limits(const Scenario& scenario, double vmax, double umax);

// Where a rollout UAV steers while pursuing target `index` of its belief: the intercept point
// of the predicted path, not the predicted position now, which a moving target will have left.
Vec2 rollout_aim(const Scenario& scenario, const Belief& belief, std::size_t index,
                 const UavState& own, double time, double vmax, double umax);

// The problem as a UAV of the mission sees it: `views` are the rows Algorithm 3 would get
// (every live UAV with its committed target), `team` the states they came from (headings), and
// `own` the selecting UAV's state. Teammates are planned with the own limits vmax and umax.
RolloutProblem make_rollout_problem(const Scenario& scenario, const Belief& belief,
                                    const UavState& own, const std::vector<UavState>& team,
                                    const SelectionProblem& views, double time, double vmax,
                                    double umax);

}  // namespace uavcov
