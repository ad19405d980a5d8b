#include "team_partition.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov {

UavId partition_proposer(UavId self, const std::vector<UavState>& team) {
  UavId proposer = self;
  for (const UavState& s : team) proposer = std::min(proposer, s.uav);
  return proposer;
}

std::vector<int> partition_rows(const std::vector<UavId>& owners, const RolloutProblem& problem) {
  std::vector<int> rows(problem.targets.size(), -1);
  if (owners.size() != rows.size()) return rows;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    for (std::size_t i = 0; i < problem.uavs.size(); ++i) {
      if (problem.uavs[i].id == owners[j]) rows[j] = static_cast<int>(i);
    }
  }
  return rows;
}

std::vector<UavId> partition_owners(const std::vector<int>& rows, const RolloutProblem& problem) {
  std::vector<UavId> owners(rows.size(), 0);
  for (std::size_t j = 0; j < rows.size(); ++j) {
    if (rows[j] >= 0 && static_cast<std::size_t>(rows[j]) < problem.uavs.size()) {
      owners[j] = problem.uavs[static_cast<std::size_t>(rows[j])].id;
    }
  }
  return owners;
}

bool proposal_due(Tick tick, double dt) {
  const double ticks = std::round(kProposalPeriod / dt);
  const Tick period = ticks >= 1.0 ? static_cast<Tick>(ticks) : 1;
  return tick % period == 0;
}

std::vector<int> propose_partition(const RolloutProblem& problem, const std::vector<int>& current) {
  const bool valid = current.size() == problem.targets.size() &&
                     std::all_of(current.begin(), current.end(), [&](int row) {
                       return row >= 0 && static_cast<std::size_t>(row) < problem.uavs.size();
                     });
  if (!valid) return search_partition(problem, {}, kPartitionTolerance).owner;
  // One search afresh, one on from the current split, sharing their tours.
  const std::vector<ScoredPartition> found =
      search_partitions(problem, {{}, current}, kPartitionTolerance);
  const ScoredPartition& fresh = found[0];
  const ScoredPartition& kept = found[1];
  return better_partition(fresh, kept, kPartitionTolerance) ? fresh.owner : kept.owner;
}

}  // namespace uavcov
