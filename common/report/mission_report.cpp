#include "mission_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavcov {

namespace {

std::vector<TargetId> target_ids(const Scenario& s) {
  std::vector<TargetId> ids;
  for (const TargetSpec& t : s.targets) ids.push_back(t.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

MissionRecorder::MissionRecorder(const Scenario& scenario, std::shared_ptr<const Terrain> terrain,
                                 Tick first_tick, RecorderOptions options)
    : scenario_(scenario),
      terrain_(std::move(terrain)),
      first_tick_(first_tick),
      next_expected_(first_tick),
      truth_tracker_(target_ids(scenario), scenario.time_of(first_tick)),
      claim_tracker_(target_ids(scenario), scenario.time_of(first_tick)),
      loss_tracker_(scenario.dt),
      occluded_ticks_(scenario.targets.size(), 0),
      keep_trajectories_(options.trajectories) {
  if (scenario.output.trajectory_period > 0.0) {
    trajectory_every_ =
        std::max<Tick>(1, std::llround(scenario.output.trajectory_period / scenario.dt));
  }
  for (const UavSpec& u : scenario.uavs) {
    track_of(u.id);
    present_[u.id] = false;
  }
  if (!keep_trajectories_) return;
  // The rows of a whole mission at once, rather than the doublings of a growing vector.
  const Tick ticks = std::max<Tick>(0, scenario.tick_count() - first_tick);
  trajectories_.reserve(static_cast<std::size_t>(ticks / trajectory_every_ + 1) *
                        (scenario.uavs.size() + scenario.targets.size()));
}

MissionRecorder::UavTrack& MissionRecorder::track_of(UavId uav) {
  const auto it = std::lower_bound(uavs_.begin(), uavs_.end(), uav,
                                   [](const UavTrack& t, UavId id) { return t.report.id < id; });
  if (it != uavs_.end() && it->report.id == uav) return *it;
  UavTrack track;
  track.report.id = uav;
  return *uavs_.insert(it, track);
}

void MissionRecorder::record(Tick tick, const std::vector<TargetTruth>& truth,
                             const std::vector<UavState>& states) {
  positions_.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) positions_[i] = {states[i].uav, states[i].position};
  compute_coverage(scenario_.camera, *terrain_, truth, positions_, coverage_);
  record(tick, truth, states, coverage_);
}

void MissionRecorder::record(Tick tick, const std::vector<TargetTruth>& truth,
                             const std::vector<UavState>& states, const TickCoverage& coverage) {
  for (Tick k = next_expected_; k < tick; ++k) missed_.push_back(k);
  next_expected_ = tick + 1;
  ++ticks_recorded_;
  const double time = scenario_.time_of(tick);

  truth_tracker_.record(tick, time, coverage.seen_by);
  for (std::size_t j = 0; j < coverage.occluded_for.size() && j < occluded_ticks_.size(); ++j) {
    if (!coverage.occluded_for[j].empty() && coverage.seen_by[j].empty()) ++occluded_ticks_[j];
  }

  // What the UAVs claim: states of tick k carry the observations of frame k - 1.
  if (tick > first_tick_) {
    claims_.resize(truth.size());
    for (auto& c : claims_) c.clear();
    for (const UavState& s : states) {
      for (const Observation& o : s.observed) {
        const auto it = std::lower_bound(truth.begin(), truth.end(), o.target,
                                         [](const TargetTruth& t, TargetId id) { return t.target < id; });
        if (it != truth.end() && it->target == o.target) {
          claims_[static_cast<std::size_t>(it - truth.begin())].push_back(s.uav);
        }
      }
    }
    for (auto& c : claims_) std::sort(c.begin(), c.end());
    claim_tracker_.record(tick - 1, scenario_.time_of(tick - 1), claims_);
  }

  loss_tracker_.record(states);

  // Who is in the team: a roster UAV whose state the tick lacks has left it (or, absent from the
  // first tick recorded, was not in it yet).
  for (auto& [id, present] : present_) {
    const bool now = std::any_of(states.begin(), states.end(),
                                 [id = id](const UavState& s) { return s.uav == id; });
    if (!now && (present || first_recorded_)) {
      team_changes_.push_back({id, time, std::nullopt});
    } else if (now && !present && !first_recorded_) {
      const auto open = std::find_if(team_changes_.rbegin(), team_changes_.rend(), [id = id](const TeamChange& c) {
        return c.uav == id && !c.back;
      });
      if (open != team_changes_.rend()) open->back = time;
    }
    present = now;
  }
  first_recorded_ = false;

  for (const UavState& s : states) {
    UavTrack& track = track_of(s.uav);
    UavReport& r = track.report;
    ++r.states;
    r.last_state_time = s.time;
    if (track.previous) {
      const Previous& last = *track.previous;
      const double interval = s.time - last.time;
      r.distance += (s.position - last.position).norm();
      if (s.mode == UavMode::avoiding) r.hold_time += interval;
      if (s.mode == UavMode::idle) r.idle_time += interval;
      if (s.pursuit != last.pursuit && s.pursuit != 0) ++r.pursuit_switches;
    } else if (s.pursuit != 0) {
      ++r.pursuit_switches;
    }
    track.previous = Previous{s.time, s.position, s.pursuit};
  }
  bool close = false;
  for (std::size_t a = 0; a < states.size(); ++a) {
    for (std::size_t b = a + 1; b < states.size(); ++b) {
      const double d = (states[a].position - states[b].position).norm();
      if (!min_separation_ || d < *min_separation_) min_separation_ = d;
      close = close || d < scenario_.uav.d_safe;
    }
  }
  if (close) ++close_moments_;

  if (keep_trajectories_ && (tick - first_tick_) % trajectory_every_ == 0) {
    for (const UavState& s : states) {
      trajectories_.push_back({time, true, s.uav,
                               Vec3(s.position.x(), s.position.y(), scenario_.camera.altitude),
                               std::atan2(s.heading.y(), s.heading.x()), s.speed, s.pursuit,
                               s.mode});
    }
    for (const TargetTruth& t : truth) {
      trajectories_.push_back({time, false, t.target, t.position, std::atan2(t.velocity.y(), t.velocity.x()),
                               t.velocity.norm(), 0, UavMode::idle});
    }
  }
}

MissionReport MissionRecorder::finish(Tick last_tick, const std::string& runner) {
  for (Tick k = next_expected_; k <= last_tick; ++k) missed_.push_back(k);
  next_expected_ = last_tick + 1;
  const double end = scenario_.time_of(last_tick);
  truth_tracker_.finish(end);
  claim_tracker_.finish(end);
  loss_tracker_.finish(end);

  MissionReport r;
  r.scenario = scenario_.name;
  r.algorithm = to_string(scenario_.algorithm);
  r.seed = scenario_.seed;
  r.duration = scenario_.duration;
  r.dt = scenario_.dt;
  r.runner = runner;
  r.camera_altitude = scenario_.camera.altitude;
  r.camera_fov = scenario_.camera.fov;
  r.region_width = scenario_.region.width;
  r.region_height = scenario_.region.height;
  r.observed_from = scenario_.time_of(first_tick_);
  r.observed_to = end;
  r.ticks_recorded = ticks_recorded_;
  r.ticks_missed = missed_;
  r.max_revisit = truth_tracker_.max_revisit();
  r.max_claimed_revisit = claim_tracker_.max_revisit();
  const auto truth = truth_tracker_.stats();
  const auto claimed = claim_tracker_.stats();
  for (std::size_t j = 0; j < truth.size(); ++j) {
    r.targets.push_back({truth[j], occluded_ticks_[j], claimed[j]});
    r.occluded_moments += occluded_ticks_[j];
  }
  for (const UavTrack& u : uavs_) r.uavs.push_back(u.report);
  r.min_separation = min_separation_;
  r.close_moments = close_moments_;
  r.visits = truth_tracker_.visits();
  r.gaps = truth_tracker_.gaps();
  r.paths_known = scenario_.estimation.paths_known;
  r.loss_summary = loss_tracker_.summary();
  r.losses = loss_tracker_.losses();
  r.trajectories = std::move(trajectories_);
  r.team_changes = team_changes_;
  std::stable_sort(r.team_changes.begin(), r.team_changes.end(),
                   [](const TeamChange& a, const TeamChange& b) { return a.left < b.left; });
  return r;
}

}  // namespace uavcov
