#include "loss_statistics.hpp"

#include <algorithm>

namespace uavcov {

void LossTracker::record(const std::vector<UavState>& states) {
  std::vector<const UavState*>& sorted = sorted_;
  sorted.clear();
  for (const UavState& s : states) sorted.push_back(&s);
  const auto by_id = [](const UavState* a, const UavState* b) { return a->uav < b->uav; };
  if (!std::is_sorted(sorted.begin(), sorted.end(), by_id)) std::sort(sorted.begin(), sorted.end(), by_id);
  // Sightings first: a target seen in this batch is not lost by a searching state of it.
  for (const UavState* s : sorted) {
    for (const Observation& o : s->observed) {
      auto& seen = last_seen_[o.target];
      seen = std::max(seen, o.time);
      const auto open = open_.find(o.target);
      if (open == open_.end()) continue;
      TargetLoss& loss = losses_[open->second];
      if (o.time < loss.start) continue;
      loss.found = o.time;
      loss.found_by = s->uav;
      loss.search_time = o.time - loss.start;
      open_.erase(open);
    }
  }
  for (const UavState* s : sorted) {
    if (s->mode != UavMode::searching || s->pursuit == 0 || open_.count(s->pursuit) != 0) continue;
    // A state answers the frame one tick before its pose and knows teammates' sightings a tick
    // later still; allow one more tick of slack.
    const auto seen = last_seen_.find(s->pursuit);
    if (seen != last_seen_.end() && seen->second >= s->time - 3.5 * dt_) continue;
    open_[s->pursuit] = losses_.size();
    losses_.push_back({s->pursuit, s->uav, s->time, std::nullopt, 0, 0.0});
  }
}

void LossTracker::finish(double end_time) {
  for (const auto& [target, index] : open_) {
    losses_[index].search_time = std::max(0.0, end_time - losses_[index].start);
  }
  open_.clear();
}

LossSummary LossTracker::summary() const {
  LossSummary out;
  std::vector<double> found;
  for (const TargetLoss& l : losses_) {
    ++out.losses;
    if (l.found) {
      ++out.found;
      found.push_back(l.search_time);
    } else {
      ++out.never_found;
    }
    out.max_search = std::max(out.max_search, l.search_time);
    out.total_search += l.search_time;
  }
  if (!found.empty()) {
    std::sort(found.begin(), found.end());
    const std::size_t n = found.size();
    out.median_search = n % 2 == 1 ? found[n / 2] : 0.5 * (found[n / 2 - 1] + found[n / 2]);
  }
  return out;
}

}  // namespace uavcov
