// Cost of one UAV's step (belief update, Voronoi pursuit selection, guidance, kinematics)
// against the team size N and the number of targets M. The paper says O(MN) for the Voronoi
// step; the complexity fit below checks it.
#include "briefing.hpp"
#include "pursuit_selection.hpp"
#include "rollout_planner.hpp"
#include "scenario_loader.hpp"
#include "uav_agent.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <sstream>

namespace {

// N UAVs on a grid and M targets sweeping a square sized so each UAV's share is figure 9's.
std::string team_yaml(int uavs, int targets) {
  std::mt19937 rng(7);
  const double side = 100.0 * std::sqrt(uavs / 2.0);
  std::uniform_real_distribution<double> coordinate(0.0, side);
  std::uniform_real_distribution<double> speed(0.1, 0.3);
  const int columns = static_cast<int>(std::ceil(std::sqrt(uavs)));
  const double spacing = side / columns;
  std::ostringstream y;
  y << "name: bench\nalgorithm: voronoi\nduration: 100\ndt: 0.1\n"
    << "region: {width: " << side << ", height: " << side << "}\nteam:\n";
  for (int i = 0; i < uavs; ++i) {
    y << "  - {id: " << i + 1 << ", position: [" << spacing * (i % columns + 0.5) << ", "
      << spacing * (i / columns + 0.5) << "], heading_deg: 0}\n";
  }
  y << "targets:\n";
  for (int j = 0; j < targets; ++j) {
    y << "  - {id: " << j + 1 << ", speed: " << speed(rng) << ", path: {kind: back_and_forth, points: [["
      << coordinate(rng) << ", " << coordinate(rng) << "], [" << coordinate(rng) << ", "
      << coordinate(rng) << "]]}}\n";
  }
  return y.str();
}

uavcov::Mission team_mission(int uavs, int targets) {
  return uavcov::make_mission(uavcov::load_scenario_text(team_yaml(uavs, targets), "bench", {}));
}

// UAVs 2..N as they start: the team UAV 1 steps with.
std::vector<uavcov::UavState> teammates_of_uav_1(const uavcov::Mission& mission, int uavs) {
  std::vector<uavcov::UavState> team;
  for (int i = 2; i <= uavs; ++i) team.push_back(uavcov::UavAgent(mission, i).initial_state());
  return team;
}

void AgentStep(benchmark::State& state) {
  const int uavs = static_cast<int>(state.range(0));
  const int targets = static_cast<int>(state.range(1));
  const uavcov::Mission mission = team_mission(uavs, targets);
  uavcov::UavAgent agent(mission, 1);
  std::vector<uavcov::UavState> team = teammates_of_uav_1(mission, uavs);
  uavcov::CameraFrame frame;
  frame.uav = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent.step(frame, team));
    ++frame.tick;
    frame.time = mission.scenario.time_of(frame.tick);
    for (uavcov::UavState& s : team) {
      s.tick = frame.tick;
      s.time = frame.time;
    }
    if (frame.tick >= mission.scenario.tick_count() - 1) {
      state.PauseTiming();
      agent = uavcov::UavAgent(mission, 1);
      frame.tick = 0;
      state.ResumeTiming();
    }
  }
  state.SetComplexityN(static_cast<std::int64_t>(uavs) * targets);
}

// The scale table's teams (M = 10 N), then M alone at N = 8 and N alone at M = 80.
BENCHMARK(AgentStep)
    ->Args({2, 20})->Args({8, 80})->Args({32, 320})->Args({64, 640})
    ->Args({8, 20})->Args({8, 320})->Args({8, 640})
    ->Args({2, 80})->Args({32, 80})->Args({64, 80})
    ->Complexity(benchmark::oN);

// As AgentStep, but as a real tick has it: every teammate reports three sightings of this tick,
// which the step fuses into the belief (N - 1) * 3 times. At 64 UAVs this, not the selection,
// was most of a tick (docs/benchmarks.md, "What a 64-UAV tick really costs").
void AgentStepWithSightings(benchmark::State& state) {
  const int uavs = static_cast<int>(state.range(0));
  const int targets = static_cast<int>(state.range(1));
  const uavcov::Mission mission = team_mission(uavs, targets);
  uavcov::UavAgent agent(mission, 1);
  std::vector<uavcov::UavState> team = teammates_of_uav_1(mission, uavs);
  constexpr int kSightingsPerTeammate = 3;
  const auto sight = [&](uavcov::Tick tick, double time) {
    std::size_t next = static_cast<std::size_t>(tick) * 7;
    for (uavcov::UavState& s : team) {
      s.tick = tick;
      s.time = time;
      s.observed.clear();
      for (int k = 0; k < kSightingsPerTeammate; ++k) {
        const uavcov::TargetPrior& prior = mission.priors[next++ % mission.priors.size()];
        s.observed.push_back({prior.target, time, prior.position, prior.velocity});
      }
    }
  };
  uavcov::CameraFrame frame;
  frame.uav = 1;
  sight(0, 0.0);
  // Writing the sightings (3 (N - 1) stores) is timed with the step: pausing the timer costs more.
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent.step(frame, team));
    ++frame.tick;
    frame.time = mission.scenario.time_of(frame.tick);
    if (frame.tick >= mission.scenario.tick_count() - 1) {
      state.PauseTiming();
      agent = uavcov::UavAgent(mission, 1);
      frame.tick = 0;
      frame.time = 0.0;
      state.ResumeTiming();
    }
    sight(frame.tick, frame.time);
  }
  state.SetComplexityN(static_cast<std::int64_t>(uavs) * targets);
}

BENCHMARK(AgentStepWithSightings)
    ->Args({2, 20})->Args({8, 80})->Args({32, 320})->Args({64, 640})->Args({128, 1280});

}  // namespace

namespace {

// Algorithm 3's selection alone (the step above runs it only when the pursuit target was
// surveyed): Voronoi cells by (20) over every UAV and target, then the largest gamma in the
// own cell. O(M N).
void VoronoiSelection(benchmark::State& state) {
  const int uavs = static_cast<int>(state.range(0));
  const int targets = static_cast<int>(state.range(1));
  std::mt19937 rng(11);
  const double side = 100.0 * std::sqrt(uavs / 2.0);
  std::uniform_real_distribution<double> coordinate(0.0, side);
  uavcov::SelectionProblem problem;
  problem.self = 1;
  for (int i = 1; i <= uavs; ++i) problem.uavs.push_back({i, {coordinate(rng), coordinate(rng)}, uavcov::kNoTarget});
  for (int j = 1; j <= targets; ++j) {
    problem.targets.push_back({j, {coordinate(rng), coordinate(rng)}, coordinate(rng), true});
  }
  for (auto _ : state) benchmark::DoNotOptimize(uavcov::select_voronoi(problem));
  state.SetComplexityN(static_cast<std::int64_t>(uavs) * targets);
}

BENCHMARK(VoronoiSelection)
    ->Args({2, 20})->Args({8, 80})->Args({32, 320})->Args({64, 640})
    ->Args({8, 20})->Args({8, 320})->Args({8, 640})
    ->Args({2, 80})->Args({32, 80})->Args({64, 80})
    ->Complexity(benchmark::oN);

}  // namespace

namespace {

// The rollout planner's choice alone (`algorithm: rollout`): the balanced partition, then one
// played-out future of the whole team per own candidate. Targets on straight lines at figure 9
// speeds, UAVs and targets spread as above. Far costlier than Algorithm 3's per choice, which is
// why it is measured only up to 16 UAVs.
void RolloutSelection(benchmark::State& state) {
  const int uavs = static_cast<int>(state.range(0));
  const int targets = static_cast<int>(state.range(1));
  std::mt19937 rng(13);
  const double side = 100.0 * std::sqrt(uavs / 2.0);
  std::uniform_real_distribution<double> coordinate(0.0, side);
  std::uniform_real_distribution<double> velocity(-0.2, 0.2);
  uavcov::RolloutProblem problem;
  problem.self = 1;
  problem.time = 100.0;
  for (int i = 1; i <= uavs; ++i) {
    problem.uavs.push_back({i, {coordinate(rng), coordinate(rng)}, {1.0, 0.0}, uavcov::kNoTarget});
  }
  for (int j = 1; j <= targets; ++j) {
    const uavcov::Vec2 start(coordinate(rng), coordinate(rng));
    const uavcov::Vec2 v(velocity(rng), velocity(rng));
    uavcov::RolloutTarget t;
    t.id = j;
    t.last_seen = 100.0 * j / targets;
    t.predict = [start, v](double time) { return uavcov::Vec2(start + v * time); };
    t.max_speed = v.norm();
    problem.targets.push_back(t);
  }
  for (auto _ : state) benchmark::DoNotOptimize(uavcov::select_rollout(problem));
}

BENCHMARK(RolloutSelection)
    ->Args({2, 5})->Args({2, 20})->Args({4, 20})->Args({8, 40})->Args({16, 80})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
