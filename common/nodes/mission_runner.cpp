#include "mission_runner.hpp"

#include "briefing.hpp"
#include "uav_agent.hpp"
#include "world_sim.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov {

Tick snapshot_interval(const Scenario& scenario) {
  return std::max<Tick>(1, std::llround(1.0 / scenario.dt));
}

MissionReport run_in_process(const Scenario& scenario, std::shared_ptr<const Terrain> terrain,
                             const RunOptions& options) {
  const Mission mission = make_mission(scenario);
  const WorldSim world(scenario, terrain);
  MissionRecorder recorder(scenario, terrain);

  std::vector<UavAgent> agents;
  agents.reserve(scenario.uavs.size());
  for (const UavSpec& u : scenario.uavs) agents.emplace_back(mission, u.id);
  std::sort(agents.begin(), agents.end(),
            [](const UavAgent& a, const UavAgent& b) { return a.id() < b.id(); });

  std::vector<UavState> states;
  for (const UavAgent& a : agents) states.push_back(a.initial_state());

  const Tick last = scenario.tick_count();
  const Tick snapshot_every = snapshot_interval(scenario);
  std::vector<UavPosition> positions(states.size());
  for (Tick k = 0; k <= last; ++k) {
    const std::vector<TargetTruth> truth = world.truth(k);
    recorder.record(k, truth, states);
    if (k == last) break;
    for (std::size_t i = 0; i < states.size(); ++i) positions[i] = {states[i].uav, states[i].position};
    const TickCoverage coverage =
        compute_coverage(scenario.camera, world.terrain(), truth, positions);
    const std::vector<CameraFrame> frames = world.camera_frames(k, truth, positions, coverage);
    // Periodic snapshots, applied as the lockstep UAV applies them: only what the state channel
    // has already delivered (measurements up to the previous tick), so nothing changes here
    // without loss; under loss, these are what resynchronise a UAV.
    if (k > 0 && k % snapshot_every == 0) {
      std::vector<BeliefSnapshot> snapshots;
      for (const UavAgent& a : agents) snapshots.push_back(a.snapshot());
      for (UavAgent& a : agents) {
        for (const BeliefSnapshot& s : snapshots) a.merge_snapshot(s, scenario.time_of(k - 1));
      }
    }
    std::vector<UavState> next;
    next.reserve(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) next.push_back(agents[i].step(frames[i], states));
    states = std::move(next);
    if (options.progress && options.progress_every > 0 && k % options.progress_every == 0) {
      options.progress(k, last);
    }
  }
  return recorder.finish(last, "in-process");
}

}  // namespace uavcov
