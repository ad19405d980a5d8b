#include "revisit_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavcov {

const char* to_string(GapKind kind) {
  switch (kind) {
    case GapKind::leading: return "leading";
    case GapKind::interior: return "interior";
    case GapKind::trailing: return "trailing";
    case GapKind::never_seen: return "never_seen";
  }
  return "interior";
}

RevisitTracker::RevisitTracker(std::vector<TargetId> targets, double start_time)
    : targets_(std::move(targets)), start_time_(start_time), open_(targets_.size()) {}

void RevisitTracker::record(Tick tick, double time,
                            const std::vector<std::vector<UavId>>& seen_by) {
  if (seen_by.size() != targets_.size()) {
    throw std::invalid_argument("coverage row does not match the number of targets");
  }
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    Open& o = open_[j];
    const bool covered = !seen_by[j].empty();
    if (o.active && (!covered || tick != o.last_tick + 1)) {
      o.previous_end = o.visit.end;
      visits_.push_back(std::move(o.visit));
      o.visit = {};
      o.active = false;
    }
    if (!covered) continue;
    if (!o.active) {
      const double since = o.previous_end.value_or(start_time_);
      if (time > since) {
        gaps_.push_back({targets_[j], since,
                         time, o.previous_end ? GapKind::interior : GapKind::leading});
      }
      o.active = true;
      o.visit.target = targets_[j];
      o.visit.start = time;
    }
    o.last_tick = tick;
    o.visit.end = time;
    for (UavId u : seen_by[j]) {
      auto& uavs = o.visit.uavs;
      const auto it = std::lower_bound(uavs.begin(), uavs.end(), u);
      if (it == uavs.end() || *it != u) uavs.insert(it, u);
    }
  }
}

void RevisitTracker::finish(double end_time) {
  if (finished_) return;
  finished_ = true;
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    Open& o = open_[j];
    if (o.active) {
      o.previous_end = o.visit.end;
      visits_.push_back(std::move(o.visit));
      o.active = false;
    }
    if (!o.previous_end) {
      gaps_.push_back({targets_[j], start_time_, end_time, GapKind::never_seen});
    } else if (end_time > *o.previous_end) {
      gaps_.push_back({targets_[j], *o.previous_end, end_time, GapKind::trailing});
    }
  }
  std::stable_sort(visits_.begin(), visits_.end(), [](const Visit& a, const Visit& b) {
    return a.start != b.start ? a.start < b.start : a.target < b.target;
  });
  std::stable_sort(gaps_.begin(), gaps_.end(), [](const Gap& a, const Gap& b) {
    return a.target != b.target ? a.target < b.target : a.start < b.start;
  });
}

std::vector<TargetRevisitStats> RevisitTracker::stats() const {
  std::vector<TargetRevisitStats> out;
  for (TargetId id : targets_) {
    TargetRevisitStats s;
    s.id = id;
    std::vector<double> lengths;
    for (const Visit& v : visits_) {
      if (v.target != id) continue;
      ++s.visits;
      if (!s.first_visit || v.start < *s.first_visit) s.first_visit = v.start;
    }
    for (const Gap& g : gaps_) {
      if (g.target == id) lengths.push_back(g.length());
    }
    s.gap_count = static_cast<int>(lengths.size());
    if (!lengths.empty()) {
      s.max_gap = *std::max_element(lengths.begin(), lengths.end());
      double sum = 0.0;
      for (double l : lengths) sum += l;
      s.mean_gap = sum / static_cast<double>(lengths.size());
      s.p95_gap = percentile(lengths, 95.0);
    }
    out.push_back(s);
  }
  return out;
}

double RevisitTracker::max_revisit() const {
  double tau = 0.0;
  for (const Gap& g : gaps_) tau = std::max(tau, g.length());
  return tau;
}

double RevisitTracker::max_revisit_until(double time) const {
  double tau = max_revisit();
  for (const Open& o : open_) {
    if (o.active) continue;
    tau = std::max(tau, time - o.previous_end.value_or(start_time_));
  }
  return tau;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

}  // namespace uavcov
