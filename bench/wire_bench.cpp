// Cost of a lockstep clock sample on the wire (idl/wire_convert, the generated types), per
// sample, at team size N with M = 10 N targets: what every UAV and the monitor do with each tick's
// clock (deserialize it, then convert and validate it: ClockReceive) and what the world does once
// a tick (convert it and serialize it: ClockSend). A clock carries N states and N frames, each
// with `sightings` observations (3 is about what a 64-UAV, 640-target team sees per camera), so
// N UAVs receiving it is N² states of work per tick spread over the machine's cores.
#include "briefing.hpp"
#include "scenario_loader.hpp"
#include "uavcovPubSubTypes.h"
#include "wire_convert.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace {

using namespace uavcov;

constexpr int kSightings = 3;

uavcov::Mission team_mission(int uavs, int targets) {
  std::ostringstream y;
  const double side = 100.0 * std::sqrt(uavs / 2.0);
  y << "name: bench\nalgorithm: voronoi\nduration: 100\ndt: 0.1\n"
    << "region: {width: " << side << ", height: " << side << "}\nteam:\n";
  for (int i = 0; i < uavs; ++i) {
    y << "  - {id: " << i + 1 << ", position: [" << (i % 8) * 10 + 5 << ", " << (i / 8) * 10 + 5
      << "], heading_deg: 0}\n";
  }
  y << "targets:\n";
  for (int j = 0; j < targets; ++j) {
    y << "  - {id: " << j + 1 << ", speed: 0.2, path: {kind: back_and_forth, points: [[1, "
      << j % 50 + 1 << "], [40, " << j % 50 + 1 << "]]}}\n";
  }
  return make_mission(load_scenario_text(y.str(), "bench", {}));
}

Observation sighting(int target, double time) {
  return {target, time, Vec2(10.0 + target, 20.0 - 0.1 * target), Vec2(0.2, -0.1)};
}

// The clock of tick 120 as the world writes it: every UAV's state of tick 119 and frame of 120.
ClockSample team_clock(int uavs, int targets) {
  ClockSample c;
  c.mission_id = "team-64x640-0123456789abcdef";  // as long as the world's (world/main.cpp)
  c.tick = 120;
  c.time = 12.0;
  for (int i = 1; i <= uavs; ++i) {
    UavState s;
    s.uav = i;
    s.tick = 119;
    s.time = 11.9;
    s.position = Vec2(3.0 * i, 40.0);
    s.heading = Vec2(0.6, 0.8);
    s.speed = 1.0;
    s.turn_rate = 0.1;
    s.pursuit = i;
    s.pursuit_since = 3.0;
    s.mode = UavMode::pursuing;
    s.sequence = 119;
    CameraFrame f;
    f.uav = i;
    f.tick = 120;
    f.time = 12.0;
    for (int k = 0; k < kSightings; ++k) {
      s.observed.push_back(sighting((i * kSightings + k) % targets + 1, 11.9));
      f.seen.push_back(sighting((i * kSightings + k + 1) % targets + 1, 12.0));
    }
    c.states.push_back(std::move(s));
    c.frames.push_back(std::move(f));
  }
  return c;
}

// Arguments: N; whether the wire sample is taken into again (DdsBus's reader keeps one) or made
// afresh each time (as it was before); whether only UAV 1's frame is converted (a lockstep UAV's
// reader, bus::ReaderOptions::only_frame_of) or every frame (the monitor's).
void ClockReceive(benchmark::State& state) {
  const int uavs = static_cast<int>(state.range(0));
  const bool reused = state.range(1) != 0;
  const Mission mission = team_mission(uavs, 10 * uavs);
  wire::Clock sent = wire::to_wire(team_clock(uavs, 10 * uavs));
  wire::ClockPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sent)());
  if (!type.serialize(&sent, &payload)) throw std::runtime_error("cannot serialize the clock");
  wire::Expectations expect{&mission};
  if (state.range(2) != 0) expect.only_frame_of = 1;
  wire::Clock kept;
  for (auto _ : state) {
    std::optional<wire::Clock> fresh;
    wire::Clock& received = reused ? kept : fresh.emplace();
    type.deserialize(&payload, &received);
    std::string why;
    auto clock = wire::from_wire(received, expect, &why);
    if (!clock) throw std::runtime_error("the clock does not convert: " + why);
    benchmark::DoNotOptimize(clock);
  }
  state.counters["bytes"] = payload.length;
}

void ClockSend(benchmark::State& state) {
  const int uavs = static_cast<int>(state.range(0));
  const ClockSample clock = team_clock(uavs, 10 * uavs);
  wire::ClockPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(1u << 20);
  for (auto _ : state) {
    wire::Clock w = wire::to_wire(clock);
    payload.length = 0;
    type.serialize(&w, &payload);
    benchmark::DoNotOptimize(payload.length);
  }
}

BENCHMARK(ClockReceive)
    ->ArgNames({"N", "reused", "own_frame"})
    ->ArgsProduct({{2, 8, 32, 64, 128}, {0, 1}, {0, 1}});
BENCHMARK(ClockSend)->Arg(2)->Arg(8)->Arg(32)->Arg(64)->Arg(128);

}  // namespace

BENCHMARK_MAIN();
