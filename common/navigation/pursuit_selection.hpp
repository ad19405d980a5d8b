#pragma once
// Pursuit-target selection: Algorithm 1 (largest gamma), Algorithm 2 (the N-by-M matrix Gamma,
// resolved by greedy matching) and Algorithm 3 (the largest gamma inside the own Voronoi cell).
// Pure functions of what the UAV knows, so each rule is testable on crafted situations.
#include "types.hpp"

#include <vector>

namespace uavcov {

inline constexpr TargetId kNoTarget = 0;

struct UavView {
  UavId id = 0;
  Vec2 position = Vec2::Zero();
  // The teammate's pursuit target while it is still unsurveyed (the teammate keeps it), or
  // kNoTarget when the teammate is choosing. Ignored for the UAV that selects.
  TargetId committed = kNoTarget;
};

struct TargetView {
  TargetId id = 0;
  Vec2 position = Vec2::Zero();  // predicted
  double beta = 0.0;
  // False for a target in view right now: it is being surveyed, pursuing it means nothing.
  bool eligible = true;
};

struct SelectionProblem {
  UavId self = 0;
  std::vector<UavView> uavs;      // every live UAV, the selecting one included
  std::vector<TargetView> targets;
};

// Algorithm 1: the eligible target with the largest gamma = beta / d; when every gamma is zero
// the nearest wins; remaining ties go to the smaller target id. Other UAVs are ignored.
TargetId select_largest_gamma(const SelectionProblem& problem);

// Algorithm 2. The paper's rule (take the element of the own row that is largest in its column)
// is not always defined, so it is resolved by greedy matching on Gamma: take the largest element
// (ties: smaller distance, then smaller UAV id, then smaller target id), assign it, strike its
// row and column, repeat. Teammates with a committed target are struck first with that target.
// Returns kNoTarget when the own row gets nothing (more choosing UAVs than free targets).
TargetId select_gamma_matrix(const SelectionProblem& problem);

// Index into problem.uavs of the Voronoi cell (20) each target falls in: the nearest UAV, ties to
// the smaller id.
std::vector<int> voronoi_owners(const std::vector<UavView>& uavs,
                                const std::vector<TargetView>& targets);

// Algorithm 3: the largest gamma among the eligible, uncommitted targets inside the own cell.
// A UAV whose cell holds no such target (an empty cell, or only targets in view or pursued by a
// teammate) does not hover: it falls back to the Algorithm 2 rule over all targets, which moves
// it towards the team's neglected targets and so gives it a cell again.
TargetId select_voronoi(const SelectionProblem& problem);

}  // namespace uavcov
