#pragma once
// Visits and revisit gaps from ground-truth coverage (DESIGN.md "Coverage, visits, revisit
// time"). A visit is a run of consecutive covered ticks; a gap is the time from the last covered
// tick of one visit to the first of the next, so tau_j is the largest gap and tau (6) the
// largest over the targets. The stretch before the first visit counts (every target is briefed
// as seen when observation starts), and so does the stretch after the last visit (censored):
// leaving it out would reward a planner that abandons a target near the end.
#include "types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace uavcov {

struct Visit {
  TargetId target = 0;
  double start = 0.0;  // time of the first covered tick, s
  double end = 0.0;    // time of the last covered tick, s
  std::vector<UavId> uavs;  // every UAV that saw it during the visit, sorted
  bool operator==(const Visit&) const = default;
};

enum class GapKind { leading, interior, trailing, never_seen };
const char* to_string(GapKind kind);

struct Gap {
  TargetId target = 0;
  double start = 0.0;
  double end = 0.0;
  GapKind kind = GapKind::interior;
  double length() const { return end - start; }
  bool operator==(const Gap&) const = default;
};

struct TargetRevisitStats {
  TargetId id = 0;
  int visits = 0;
  std::optional<double> first_visit;  // s
  double max_gap = 0.0;   // tau_j, s
  double mean_gap = 0.0;  // s, 0 without gaps
  double p95_gap = 0.0;   // nearest rank, s
  int gap_count = 0;
  bool operator==(const TargetRevisitStats&) const = default;
};

class RevisitTracker {
 public:
  // `start_time` is when observation starts (0 for a full mission; later for a late monitor).
  RevisitTracker(std::vector<TargetId> targets, double start_time);

  // Coverage at one tick, in the order of the targets given to the constructor. Ticks must come
  // in increasing order; a skipped tick counts as uncovered.
  void record(Tick tick, double time, const std::vector<std::vector<UavId>>& seen_by);
  // Closes open visits and adds the trailing gaps at end_time. Call once.
  void finish(double end_time);

  const std::vector<Visit>& visits() const { return visits_; }  // ordered by start, then target
  const std::vector<Gap>& gaps() const { return gaps_; }
  std::vector<TargetRevisitStats> stats() const;
  // tau of (6): the largest gap of any target.
  double max_revisit() const;
  // tau so far at `time`, counting the gaps still open then (for live progress).
  double max_revisit_until(double time) const;

 private:
  struct Open {
    bool active = false;
    Tick last_tick = 0;
    Visit visit;
    std::optional<double> previous_end;
  };
  std::vector<TargetId> targets_;
  double start_time_;
  std::vector<Open> open_;
  std::vector<Visit> visits_;
  std::vector<Gap> gaps_;
  bool finished_ = false;
};

// Nearest-rank percentile (p in (0, 100]) of unsorted values; 0 for none.
double percentile(std::vector<double> values, double p);

}  // namespace uavcov
