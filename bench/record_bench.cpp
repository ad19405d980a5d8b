// Cost of recording one sample in the monitor (tools/record), per sample: what DdsBus's tap
// does with a clock sample of figure 9's size (two UAVs, each seeing a target), serializing it
// again, and what the Recorder then does with it, stamping it and copying it into the open
// chunk, the chunks written to a file. A lockstep run records about two samples a tick (a clock
// and a truth frame), so this times 2 over the run's ticks is what recording adds to the monitor.
#include "recorder.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace {

using namespace uavcov;

wire::Observation observation(int target) {
  wire::Observation o;
  o.target_id(target);
  o.time_s(12.3);
  o.position_m().x(40.0 + target);
  o.position_m().y(60.0 - target);
  o.velocity_mps().x(0.2);
  o.velocity_mps().y(-0.1);
  return o;
}

wire::Clock fig9_clock() {
  wire::Clock clock;
  clock.mission_id("fig9-0123456789abcdef");
  clock.time_s(12.3);
  for (int uav = 1; uav <= 2; ++uav) {
    wire::UavState s;
    s.uav_id(uav);
    s.session(0x1234567890abcdefULL);
    s.mission_id(clock.mission_id());
    s.time_s(12.3);
    s.position_m().x(30.0 * uav);
    s.position_m().y(50.0);
    s.heading().x(0.6);
    s.heading().y(0.8);
    s.speed_mps(1.0);
    s.pursuit_target(uav);
    s.observed().push_back(observation(uav));
    clock.states().push_back(s);
    wire::CameraFrame f;
    f.uav_id(uav);
    f.time_s(12.3);
    f.seen().push_back(observation(uav + 2));
    clock.frames().push_back(f);
  }
  return clock;
}

void BM_RecordClockSample(benchmark::State& state) {
  wire::Clock clock = fig9_clock();
  wire::ClockPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  const auto file = std::filesystem::temp_directory_path() /
                    ("uavcov-record-bench-" + std::to_string(getpid()) + ".mcap");
  nodes::NullLog log;
  record::RecordingTimebase time;
  record::Recorder recorder(file, nodes::MonitorConfig{}, time, log);
  for (auto _ : state) {
    clock.tick(clock.tick() + 1);
    payload.reserve(type.getSerializedSizeProvider(&clock)());
    if (!type.serialize(&clock, &payload)) state.SkipWithError("the clock does not serialize");
    recorder.sample({wire::topics::kClock, type.getName(), payload.data, payload.length, 0});
  }
  recorder.close();
  state.counters["sample_bytes"] = payload.length;
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * payload.length);
  std::filesystem::remove(file);
}
BENCHMARK(BM_RecordClockSample);

}  // namespace

BENCHMARK_MAIN();
