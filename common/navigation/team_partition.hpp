#pragma once
// The split of the targets the rollout team agrees on. Each UAV computing its own split when it
// chose made the splits disagree from one choice to the next (docs/results.md: the owner of
// team4's worst target changed eight times in 114 s, and nobody went). Now the live UAV of the
// smallest id proposes: it carries its split in every state it sends (UavState::partition), and
// every UAV, the proposer too, plans inside the split of the proposer's latest state, so all
// plan inside the same one: the lockstep clock delivers that state to all in the same tick.
// A UAV that joins late adopts the split from the first proposer's state it gets (until then it
// plans inside a split of its own); when the proposer is lost, the next smallest id proposes at
// once. Every kProposalPeriod (0.5 s) the proposer splits again, from the current split and
// afresh, and keeps the better; in between it sends the split it made last. Splitting in every
// tick cost a team4 mission 2.6 times Algorithm 3's CPU time (1.7 times so); keeping a split for
// a margin or a longer period (5 s of tour, 5 s) made τ worse (docs/results.md, "the agreed
// split"), and 1 s made fig11's worse (seeds 1-10, median 58.2 -> 62.5 s).
#include "messages.hpp"
#include "rollout_planner.hpp"

#include <vector>

namespace uavcov {

// The live UAV that proposes: the smallest id among the UAV itself and the teammates heard.
UavId partition_proposer(UavId self, const std::vector<UavState>& team);

// The split in problem rows (-1: nobody's, or an owner not in the problem) from owner ids in
// target order, and back (0: nobody's). Owner lists of another length than the targets give
// all -1.
std::vector<int> partition_rows(const std::vector<UavId>& owners, const RolloutProblem& problem);
std::vector<UavId> partition_owners(const std::vector<int>& rows, const RolloutProblem& problem);

// The proposer's split for this tick: the better (by balanced_partition's comparison) of a
// fresh one, searched from the Voronoi cells, and the `current` one searched on from where it
// is (rows; empty or with a target of nobody's: a fresh one only). Ties keep the current one.
std::vector<int> propose_partition(const RolloutProblem& problem, const std::vector<int>& current);

// How often the proposer splits again, s; in between it keeps sending the split it made last.
inline constexpr double kProposalPeriod = 0.5;
// Whether the proposer splits again at `tick` (ticks of `dt` seconds): every kProposalPeriod,
// counted from tick 0 (at least every tick), so that every runner of the mission splits at the
// same ticks.
bool proposal_due(Tick tick, double dt);

}  // namespace uavcov
