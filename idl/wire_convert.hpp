#pragma once
// The one place where wire types (generated from uavcov.idl) and domain types (common/) meet.
// Every from_wire validates: a sample that is malformed (NaN, infinite, out of range, unknown
// id, enumeration out of range, oversized) yields no value and a reason, and the caller counts
// and drops it. Nothing from the bus is trusted.
#include "messages.hpp"
#include "mission.hpp"
#include "uavcov.h"

#include <optional>
#include <string>
#include <vector>

namespace uavcov::wire {

enum class TimeMode : std::uint8_t { lockstep = 0, realtime = 1 };

struct MissionRuntime {
  std::string mission_id;
  TimeMode mode = TimeMode::lockstep;
  double rate = 1.0;
};

// What a receiver checks samples against: the mission it flies.
struct Expectations {
  const uavcov::Mission* mission = nullptr;
};

wire::Mission to_wire(const uavcov::Mission& mission, const MissionRuntime& runtime);
// The mission as the UAV may know it: paths only when the scenario says they are known.
std::optional<uavcov::Mission> from_wire(const wire::Mission& m, MissionRuntime* runtime,
                                         std::string* why);

wire::CameraFrame to_wire(const uavcov::CameraFrame& f);
std::optional<uavcov::CameraFrame> from_wire(const wire::CameraFrame& f, const Expectations& e,
                                             std::string* why);

// One tick as the clock topic carries it (uavcov.idl: why the frames and states travel inside).
struct ClockTick {
  Tick tick = 0;
  double time = 0.0;
  bool finished = false;
  std::uint64_t barrier_timeouts = 0;
  std::vector<uavcov::UavState> states;  // the live UAVs' states the world used, by id
  std::vector<uavcov::CameraFrame> frames;
};

wire::Clock to_wire(const ClockTick& c, const std::string& mission_id);
// Also checks the tick is consistent: frames of this tick, at most one state and frame per UAV.
std::optional<ClockTick> from_wire(const wire::Clock& c, const Expectations& e, std::string* why);

wire::UavState to_wire(const uavcov::UavState& s, const std::string& mission_id,
                       std::uint64_t session);
std::optional<uavcov::UavState> from_wire(const wire::UavState& s, const Expectations& e,
                                          std::string* why);

wire::BeliefSnapshot to_wire(const uavcov::BeliefSnapshot& b, const std::string& mission_id);
std::optional<uavcov::BeliefSnapshot> from_wire(const wire::BeliefSnapshot& b,
                                                const Expectations& e, std::string* why);

// Every target's truth at one tick.
wire::TruthFrame to_wire(Tick tick, double time, const std::vector<uavcov::TargetTruth>& truth,
                         const std::string& mission_id);
// Sorted by target id; one row per target of the mission (when e.mission is set), no duplicates.
std::optional<std::vector<uavcov::TargetTruth>> from_wire(const wire::TruthFrame& f,
                                                          const Expectations& e, std::string* why);

}  // namespace uavcov::wire
