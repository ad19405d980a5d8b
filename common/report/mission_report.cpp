#include "mission_report.hpp"

#include "world_sim.hpp"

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
                                 Tick first_tick)
    : scenario_(scenario),
      terrain_(std::move(terrain)),
      first_tick_(first_tick),
      next_expected_(first_tick),
      truth_tracker_(target_ids(scenario), scenario.time_of(first_tick)),
      claim_tracker_(target_ids(scenario), scenario.time_of(first_tick)),
      loss_tracker_(scenario.dt),
      occluded_ticks_(scenario.targets.size(), 0) {
  if (scenario.output.trajectory_period > 0.0) {
    trajectory_every_ =
        std::max<Tick>(1, std::llround(scenario.output.trajectory_period / scenario.dt));
  }
  for (const UavSpec& u : scenario.uavs) {
    uavs_[u.id].id = u.id;
    present_[u.id] = false;
  }
}

void MissionRecorder::record(Tick tick, const std::vector<TargetTruth>& truth,
                             const std::vector<UavState>& states) {
  for (Tick k = next_expected_; k < tick; ++k) missed_.push_back(k);
  next_expected_ = tick + 1;
  ++ticks_recorded_;
  const double time = scenario_.time_of(tick);

  std::vector<UavPosition> positions;
  positions.reserve(states.size());
  for (const UavState& s : states) positions.push_back({s.uav, s.position});
  const TickCoverage coverage = compute_coverage(scenario_.camera, *terrain_, truth, positions);
  truth_tracker_.record(tick, time, coverage.seen_by);
  for (std::size_t j = 0; j < coverage.occluded_for.size() && j < occluded_ticks_.size(); ++j) {
    if (!coverage.occluded_for[j].empty() && coverage.seen_by[j].empty()) ++occluded_ticks_[j];
  }

  // What the UAVs claim: states of tick k carry the observations of frame k - 1.
  if (tick > first_tick_) {
    std::vector<std::vector<UavId>> claims(truth.size());
    for (const UavState& s : states) {
      for (const Observation& o : s.observed) {
        const auto it = std::lower_bound(truth.begin(), truth.end(), o.target,
                                         [](const TargetTruth& t, TargetId id) { return t.target < id; });
        if (it != truth.end() && it->target == o.target) {
          claims[static_cast<std::size_t>(it - truth.begin())].push_back(s.uav);
        }
      }
    }
    for (auto& c : claims) std::sort(c.begin(), c.end());
    claim_tracker_.record(tick - 1, scenario_.time_of(tick - 1), claims);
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
    UavReport& r = uavs_[s.uav];
    r.id = s.uav;
    ++r.states;
    r.last_state_time = s.time;
    const auto last = last_state_.find(s.uav);
    if (last != last_state_.end()) {
      const double interval = s.time - last->second.time;
      r.distance += (s.position - last->second.position).norm();
      if (s.mode == UavMode::avoiding) r.hold_time += interval;
      if (s.mode == UavMode::idle) r.idle_time += interval;
      if (s.pursuit != last->second.pursuit && s.pursuit != 0) ++r.pursuit_switches;
    } else if (s.pursuit != 0) {
      ++r.pursuit_switches;
    }
    last_state_[s.uav] = s;
    last_state_[s.uav].observed.clear();
  }
  for (std::size_t a = 0; a < states.size(); ++a) {
    for (std::size_t b = a + 1; b < states.size(); ++b) {
      const double d = (states[a].position - states[b].position).norm();
      if (!min_separation_ || d < *min_separation_) min_separation_ = d;
    }
  }

  if ((tick - first_tick_) % trajectory_every_ == 0) {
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
  for (const auto& [id, u] : uavs_) r.uavs.push_back(u);
  r.min_separation = min_separation_;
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
