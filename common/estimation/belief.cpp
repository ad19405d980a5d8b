#include "belief.hpp"

#include <algorithm>

namespace uavcov {

Belief::Belief(const Mission& mission) : visit_gap_(1.5 * mission.scenario.dt) {
  const Scenario& s = mission.scenario;
  entries_.reserve(mission.priors.size());
  for (const TargetPrior& prior : mission.priors) {
    Slot slot;
    slot.entry.target = prior.target;
    slot.entry.last_seen = 0.0;  // every target counts as seen at t = 0
    slot.entry.measurement = {prior.target, 0.0, prior.position, prior.velocity};
    slot.entry.observer = 0;
    const auto spec = std::find_if(s.targets.begin(), s.targets.end(),
                                   [&](const TargetSpec& t) { return t.id == prior.target; });
    if (s.estimation.paths_known && spec != s.targets.end()) {
      slot.predictor = std::make_unique<PathPredictor>(std::make_shared<TargetPath>(spec->path));
    } else {
      slot.predictor = std::make_unique<KalmanPredictor>(s.region, kalman_config(s.estimation));
    }
    slot.predictor->observe(slot.entry.measurement, 0, true);
    entries_.push_back(std::move(slot));
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const Slot& a, const Slot& b) { return a.entry.target < b.entry.target; });
}

Belief::Belief(const Belief& other) : visit_gap_(other.visit_gap_) { *this = other; }

Belief& Belief::operator=(const Belief& other) {
  if (this == &other) return *this;
  visit_gap_ = other.visit_gap_;
  entries_.clear();
  entries_.reserve(other.entries_.size());
  for (const Slot& s : other.entries_) {
    entries_.push_back({s.entry, s.predictor->clone(), s.record});
  }
  return *this;
}

int Belief::index_of(TargetId target) const {
  // Targets are usually numbered 1..M, and the entries are sorted by id: then the id is the place.
  const auto guess = static_cast<std::size_t>(target) - 1;
  if (target >= 1 && guess < entries_.size() && entries_[guess].entry.target == target) {
    return static_cast<int>(guess);
  }
  const auto it = std::lower_bound(
      entries_.begin(), entries_.end(), target,
      [](const Slot& slot, TargetId id) { return slot.entry.target < id; });
  if (it == entries_.end() || it->entry.target != target) return -1;
  return static_cast<int>(it - entries_.begin());
}

bool Belief::merge(const Observation& measurement, UavId observer) {
  const int index = index_of(measurement.target);
  if (index < 0) return false;
  Slot& slot = entries_[static_cast<std::size_t>(index)];
  TargetBeliefEntry& e = slot.entry;
  const bool newer = measurement.time > e.last_seen;
  // A real measurement beats the briefing (observer 0) at the same instant.
  const bool tie_wins = measurement.time == e.last_seen && observer != 0 &&
                        (e.observer == 0 || observer < e.observer);
  // A filter fuses every measurement, the freshest or not (the path predictor only the freshest).
  slot.predictor->observe(measurement, observer, newer || tie_wins);
  if (!newer && !tie_wins) return false;
  // The first real measurement is a visit even when it ties the briefing at t = 0.
  if (newer || slot.record.visits == 0) {
    const double gap = measurement.time - e.last_seen;
    if (gap > visit_gap_ || slot.record.visits == 0) {
      ++slot.record.visits;
      slot.record.max_gap = std::max(slot.record.max_gap, gap);
    }
  }
  e.last_seen = measurement.time;
  e.measurement = measurement;
  e.observer = observer;
  return true;
}

int Belief::merge(const BeliefSnapshot& snapshot, double up_to_time) {
  int changed = 0;
  for (const TargetBeliefEntry& e : snapshot.targets) {
    if (e.observer == 0 || e.last_seen > up_to_time) continue;
    if (merge(e.measurement, e.observer)) ++changed;
  }
  return changed;
}

Mat2 Belief::covariance_at(std::size_t index, double time) const {
  return entries_[index].predictor->position_covariance(time);
}

BeliefSnapshot Belief::snapshot(UavId self, double time) const {
  BeliefSnapshot snap;
  snap.uav = self;
  snap.time = time;
  snap.targets.reserve(entries_.size());
  for (const Slot& s : entries_) snap.targets.push_back(s.entry);
  return snap;
}

}  // namespace uavcov
