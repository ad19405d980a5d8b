#pragma once
// Lost targets and the searches for them, counted from what the bus carries (so the in-process
// runner and uavcov-monitor count alike): a loss of target j opens at the first UAV state in
// mode `searching` with pursuit target j, and closes at the first observation of j by any UAV
// after that. A loss still open when the mission ends is a target never found again.
#include "messages.hpp"
#include "types.hpp"

#include <map>
#include <optional>
#include <vector>

namespace uavcov {

struct TargetLoss {
  TargetId target = 0;
  UavId searcher = 0;             // the UAV that declared it
  double start = 0.0;             // s, time of that UAV's first searching state
  std::optional<double> found;    // s, time of the first observation after start
  UavId found_by = 0;
  double search_time = 0.0;       // found - start; for a loss never closed, mission end - start
  bool operator==(const TargetLoss&) const = default;
};

struct LossSummary {
  int losses = 0;
  int found = 0;
  int never_found = 0;        // losses still open at the end
  double median_search = 0.0; // s, over the losses found again (0 without)
  double max_search = 0.0;    // s, over every loss (an open one counts until the end)
  double total_search = 0.0;  // s, sum over every loss
  bool operator==(const LossSummary&) const = default;
};

class LossTracker {
 public:
  // `dt` is the tick length: a searching state within a few ticks of a sighting of its target
  // is the searcher not having heard of the sighting yet, not a new loss.
  explicit LossTracker(double dt) : dt_(dt) {}

  // The UAV states of one tick (any order), ticks in increasing order.
  void record(const std::vector<UavState>& states);
  void finish(double end_time);

  const std::vector<TargetLoss>& losses() const { return losses_; }  // by start, then target
  LossSummary summary() const;

 private:
  double dt_;
  std::vector<TargetLoss> losses_;
  std::map<TargetId, std::size_t> open_;    // target -> index in losses_
  std::map<TargetId, double> last_seen_;    // target -> latest observation time
  std::vector<const UavState*> sorted_;     // scratch of record(), kept for its capacity
};

}  // namespace uavcov
