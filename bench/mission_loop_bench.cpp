// The in-process mission loop of figure 9 and the world and report kernels it calls every tick
// (issue 19: the loop at 1 000 000 ticks/s). `MissionLoop` is run_in_process as `uavcov sim`
// calls it, without writing the report files; the kernels replay a tape of figure 9's mission
// (truth, UAV positions and states of every tick), so each is measured on the inputs the loop
// really gives it (a window of it: see kWindow). docs/benchmarks.md has the figures.
#include "briefing.hpp"
#include "mission_report.hpp"
#include "mission_runner.hpp"
#include "scenario_loader.hpp"
#include "terrain_factory.hpp"
#include "uav_agent.hpp"
#include "uav_node.hpp"
#include "world_sim.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#ifndef UAVCOV_SCENARIO_DIR
#define UAVCOV_SCENARIO_DIR "scenarios"
#endif

namespace uavcov {
namespace {

Scenario shipped(const std::string& name) {
  return load_scenario_file(std::string(UAVCOV_SCENARIO_DIR) + "/" + name + ".yaml", {});
}

// What the loop hands the kernels at every tick of one mission.
struct Tape {
  Scenario scenario;
  std::shared_ptr<const Terrain> terrain;
  std::vector<std::vector<TargetTruth>> truth;       // per tick
  std::vector<std::vector<UavPosition>> positions;   // per tick
  std::vector<std::vector<UavState>> states;         // per tick
  std::vector<TickCoverage> coverage;                // per tick
};

// The runner's loop (common/nodes/mission_runner.cpp), kept here only to record its inputs.
Tape record_tape(const std::string& name) {
  Tape tape{shipped(name), nullptr, {}, {}, {}, {}};
  tape.terrain = make_terrain(tape.scenario);
  const Mission mission = make_mission(tape.scenario);
  const WorldSim world(tape.scenario, tape.terrain);
  std::vector<UavAgent> agents;
  for (const UavSpec& u : tape.scenario.uavs) agents.emplace_back(mission, u.id);
  std::sort(agents.begin(), agents.end(),
            [](const UavAgent& a, const UavAgent& b) { return a.id() < b.id(); });
  std::vector<UavState> states;
  for (const UavAgent& a : agents) states.push_back(a.initial_state());
  const Tick last = tape.scenario.tick_count();
  for (Tick k = 0; k <= last; ++k) {
    tape.truth.push_back(world.truth(k));
    tape.states.push_back(states);
    std::vector<UavPosition> positions;
    for (const UavState& s : states) positions.push_back({s.uav, s.position});
    tape.coverage.push_back(compute_coverage(tape.scenario.camera, *tape.terrain, tape.truth.back(), positions));
    tape.positions.push_back(positions);
    if (k == last) break;
    const auto frames = world.camera_frames(k, tape.truth.back(), positions, tape.coverage.back());
    std::vector<UavState> next;
    for (std::size_t i = 0; i < agents.size(); ++i) next.push_back(agents[i].step(frames[i], states));
    states = std::move(next);
  }
  return tape;
}

const Tape& tape(const std::string& name) {
  static std::map<std::string, Tape> tapes;
  auto it = tapes.find(name);
  if (it == tapes.end()) it = tapes.emplace(name, record_tape(name)).first;
  return it->second;
}

const char* const kScenarios[] = {"fig9", "fig11", "team4"};

void set_ticks_rate(benchmark::State& state, std::int64_t ticks) {
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
}

// The whole in-process mission: world, agents and recorder, the report built but not written.
void MissionLoop(benchmark::State& state) {
  const Scenario scenario = shipped(kScenarios[state.range(0)]);
  const auto terrain = make_terrain(scenario);
  std::int64_t ticks = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(run_in_process(scenario, terrain));
    ticks += scenario.tick_count();
  }
  set_ticks_rate(state, ticks);
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(MissionLoop)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// run_in_process's loop again, on the kernels' buffer overloads and with the world's coverage
// handed to the recorder: what the kernels allow today's agents, for the loop's rewrite to
// measure itself against. Checked once against run_in_process (visits, gaps, trajectories
// equal), or the benchmark reports an error instead of a number.
MissionReport loop_on_buffers(const Scenario& scenario, const std::shared_ptr<const Terrain>& terrain,
                              RecorderOptions options) {
  const Mission mission = make_mission(scenario);
  const WorldSim world(scenario, terrain);
  MissionRecorder recorder(scenario, terrain, 0, options);
  std::vector<UavAgent> agents;
  for (const UavSpec& u : scenario.uavs) agents.emplace_back(mission, u.id);
  std::sort(agents.begin(), agents.end(),
            [](const UavAgent& a, const UavAgent& b) { return a.id() < b.id(); });
  std::vector<UavState> states, next;
  for (const UavAgent& a : agents) states.push_back(a.initial_state());
  std::vector<TargetTruth> truth;
  std::vector<UavPosition> positions(states.size());
  TickCoverage coverage;
  std::vector<CameraFrame> frames;
  std::vector<BeliefSnapshot> snapshots;
  const Tick last = scenario.tick_count();
  const Tick snapshot_every = nodes::snapshot_interval(scenario);
  for (Tick k = 0; k <= last; ++k) {
    world.truth(k, truth);
    for (std::size_t i = 0; i < states.size(); ++i) positions[i] = {states[i].uav, states[i].position};
    compute_coverage(scenario.camera, *terrain, truth, positions, coverage);
    recorder.record(k, truth, states, coverage);
    if (k == last) break;
    world.camera_frames(k, truth, positions, coverage, frames);
    if (k > 0 && k % snapshot_every == 0) {
      snapshots.clear();
      for (const UavAgent& a : agents) snapshots.push_back(a.snapshot());
      for (UavAgent& a : agents) {
        for (const BeliefSnapshot& b : snapshots) a.merge_snapshot(b, scenario.time_of(k - 1));
      }
    }
    next.clear();
    for (std::size_t i = 0; i < agents.size(); ++i) next.push_back(agents[i].step(frames[i], states));
    std::swap(states, next);
  }
  return recorder.finish(last, "in-process");
}

bool same_report(const MissionReport& a, const MissionReport& b) {
  if (a.visits.size() != b.visits.size() || a.gaps.size() != b.gaps.size() ||
      a.trajectories.size() != b.trajectories.size() || a.max_revisit != b.max_revisit) {
    return false;
  }
  for (std::size_t i = 0; i < a.visits.size(); ++i) {
    if (a.visits[i].target != b.visits[i].target || a.visits[i].start != b.visits[i].start ||
        a.visits[i].end != b.visits[i].end || a.visits[i].uavs != b.visits[i].uavs) {
      return false;
    }
  }
  for (std::size_t i = 0; i < a.gaps.size(); ++i) {
    if (a.gaps[i].start != b.gaps[i].start || a.gaps[i].end != b.gaps[i].end) return false;
  }
  for (std::size_t i = 0; i < a.trajectories.size(); ++i) {
    const TrajectoryRow& x = a.trajectories[i];
    const TrajectoryRow& y = b.trajectories[i];
    if (x.position != y.position || x.heading != y.heading || x.speed != y.speed || x.id != y.id) return false;
  }
  return true;
}

// Second argument 1: without trajectory rows (what a sweep keeps).
void MissionLoopOnBuffers(benchmark::State& state) {
  const Scenario scenario = shipped(kScenarios[state.range(0)]);
  const auto terrain = make_terrain(scenario);
  RecorderOptions options;
  options.trajectories = state.range(1) == 0;
  MissionReport reference = run_in_process(scenario, terrain);
  if (!options.trajectories) reference.trajectories.clear();
  if (!same_report(loop_on_buffers(scenario, terrain, options), reference)) {
    state.SkipWithError("the loop on buffers does not give run_in_process's report");
    return;
  }
  std::int64_t ticks = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop_on_buffers(scenario, terrain, options));
    ticks += scenario.tick_count();
  }
  set_ticks_rate(state, ticks);
  state.SetLabel(std::string(kScenarios[state.range(0)]) + (options.trajectories ? "" : ", no rows"));
}
BENCHMARK(MissionLoopOnBuffers)
    ->Args({0, 0})->Args({1, 0})->Args({2, 0})->Args({0, 1})->Args({1, 1})->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

// The kernels replay a window of the tape, 256 ticks from t = 200 s on, over and over: inputs
// that fit in the cache, as the loop's own (written the moment before) do. Replaying the whole
// mission instead measures mostly cache misses on the tape.
constexpr std::size_t kWindowStart = 2000;
constexpr std::size_t kWindow = 256;

struct Window {
  std::size_t i = 0;
  std::size_t tick() const { return kWindowStart + i; }
  void next() { i = i + 1 == kWindow ? 0 : i + 1; }
};

// Ground truth of every target at one tick.
void WorldTruth(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  const WorldSim world(t.scenario, t.terrain);
  Window w;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.truth(static_cast<Tick>(w.tick())));
    w.next();
  }
  set_ticks_rate(state, static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(WorldTruth)->Arg(0)->Arg(1)->Arg(2);

// Who sees which target at one tick (the world's camera and the recorder both ask).
void Coverage(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  Window w;
  for (auto _ : state) {
    const std::size_t k = w.tick();
    benchmark::DoNotOptimize(compute_coverage(t.scenario.camera, *t.terrain, t.truth[k], t.positions[k]));
    w.next();
  }
  set_ticks_rate(state, static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(Coverage)->Arg(0)->Arg(1)->Arg(2);

// The camera frames of one tick, from its coverage (measurement noise drawn per sighting).
void CameraFrames(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  const WorldSim world(t.scenario, t.terrain);
  Window w;
  for (auto _ : state) {
    const std::size_t k = w.tick();
    benchmark::DoNotOptimize(world.camera_frames(static_cast<Tick>(k), t.truth[k], t.positions[k], t.coverage[k]));
    w.next();
  }
  set_ticks_rate(state, static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(CameraFrames)->Arg(0)->Arg(1)->Arg(2);

// The world's part of a tick as today's loop calls it: truth, coverage, camera frames.
void WorldTick(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  const WorldSim world(t.scenario, t.terrain);
  Window w;
  for (auto _ : state) {
    const std::size_t k = w.tick();
    const auto truth = world.truth(static_cast<Tick>(k));
    const auto coverage = compute_coverage(t.scenario.camera, *t.terrain, truth, t.positions[k]);
    benchmark::DoNotOptimize(world.camera_frames(static_cast<Tick>(k), truth, t.positions[k], coverage));
    w.next();
  }
  set_ticks_rate(state, static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(WorldTick)->Arg(0)->Arg(1)->Arg(2);

// The same into buffers kept from tick to tick (the overloads a loop without allocations uses).
void WorldTickInto(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  const WorldSim world(t.scenario, t.terrain);
  std::vector<TargetTruth> truth;
  TickCoverage coverage;
  std::vector<CameraFrame> frames;
  Window w;
  for (auto _ : state) {
    const std::size_t k = w.tick();
    world.truth(static_cast<Tick>(k), truth);
    compute_coverage(t.scenario.camera, *t.terrain, truth, t.positions[k], coverage);
    world.camera_frames(static_cast<Tick>(k), truth, t.positions[k], coverage, frames);
    benchmark::DoNotOptimize(frames.data());
    w.next();
  }
  set_ticks_rate(state, static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(WorldTickInto)->Arg(0)->Arg(1)->Arg(2);

// The recorder's tick over a whole mission (so that its trackers and rows grow as in a run),
// fed from the window: coverage again (the monitor's own count), revisit, claim and loss
// trackers, per-UAV sums, separation and the trajectory rows.
void RecorderRecord(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  const Tick last = t.scenario.tick_count();
  std::int64_t ticks = 0;
  for (auto _ : state) {
    MissionRecorder recorder(t.scenario, t.terrain);
    Window w;
    for (Tick k = 0; k <= last; ++k, w.next()) recorder.record(k, t.truth[w.tick()], t.states[w.tick()]);
    benchmark::DoNotOptimize(recorder.ticks_recorded());
    ticks += last + 1;
  }
  set_ticks_rate(state, ticks);
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(RecorderRecord)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The same given the world's coverage of each tick, which the recorder then does not count
// again; with the second argument 1 also without trajectory rows (a sweep's runs).
void RecorderRecordGivenCoverage(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  RecorderOptions options;
  options.trajectories = state.range(1) == 0;
  const Tick last = t.scenario.tick_count();
  std::int64_t ticks = 0;
  for (auto _ : state) {
    MissionRecorder recorder(t.scenario, t.terrain, 0, options);
    Window w;
    for (Tick k = 0; k <= last; ++k, w.next()) {
      recorder.record(k, t.truth[w.tick()], t.states[w.tick()], t.coverage[w.tick()]);
    }
    benchmark::DoNotOptimize(recorder.ticks_recorded());
    ticks += last + 1;
  }
  set_ticks_rate(state, ticks);
  state.SetLabel(std::string(kScenarios[state.range(0)]) + (options.trajectories ? "" : ", no rows"));
}
BENCHMARK(RecorderRecordGivenCoverage)
    ->Args({0, 0})->Args({1, 0})->Args({2, 0})->Args({0, 1})->Args({1, 1})->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

// The recorder's close: statistics, visits, gaps, losses and the report, after a whole mission
// of the tape.
void RecorderFinish(benchmark::State& state) {
  const Tape& t = tape(kScenarios[state.range(0)]);
  for (auto _ : state) {
    state.PauseTiming();
    MissionRecorder recorder(t.scenario, t.terrain);
    for (std::size_t k = 0; k < t.truth.size(); ++k) recorder.record(static_cast<Tick>(k), t.truth[k], t.states[k]);
    state.ResumeTiming();
    benchmark::DoNotOptimize(recorder.finish(static_cast<Tick>(t.truth.size() - 1), "in-process"));
  }
  state.SetLabel(kScenarios[state.range(0)]);
}
BENCHMARK(RecorderFinish)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->Iterations(200);

// Ground height under a target (the truth asks it of every target every tick): fig11's
// 1001 x 1001 grid, at the targets' positions of the tape.
void TerrainHeight(benchmark::State& state) {
  const Tape& t = tape("fig11");
  std::vector<Vec2> points;
  for (const auto& row : t.truth) {
    for (const TargetTruth& x : row) points.push_back(x.position.head<2>());
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t.terrain->height(points[i]));
    i = i + 1 == points.size() ? 0 : i + 1;
  }
}
BENCHMARK(TerrainHeight);

}  // namespace
}  // namespace uavcov
