#pragma once
// What travels on each topic of the bus (DESIGN.md "Topics"), as plain structs: the messages of
// messages.hpp with what the protocol adds around them (the mission they belong to, the writer's
// session). The nodes exchange these over either bus; idl/wire_convert turns them into the wire
// types and back.
#include "enum_table.hpp"
#include "messages.hpp"
#include "mission.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace uavcov {

class Terrain;

enum class TimeMode : std::uint8_t {
  lockstep = 0,  // the world waits for every live UAV's answer before the next tick
  realtime = 1,  // the world ticks on the wall clock and waits for nobody
};
template <>
struct EnumTable<TimeMode> {
  static constexpr std::array table = {
      EnumName<TimeMode>{TimeMode::lockstep, "lockstep"},
      EnumName<TimeMode>{TimeMode::realtime, "realtime"},
  };
};

// mission (world -> all, durable): the briefing.
struct MissionSample {
  std::string mission_id;  // unique per world start: a restarted world is a new mission
  TimeMode mode = TimeMode::lockstep;
  double rate = 1.0;       // real time: sim seconds per wall second
  Mission mission;         // as_briefed: what the team may know

  bool operator==(const MissionSample&) const = default;
};

// terrain (world -> all, durable): the ground the world's camera uses.
struct TerrainSample {
  std::string mission_id;
  TerrainKind kind = TerrainKind::flat;
  std::shared_ptr<const Terrain> terrain;
};

// clock (world -> UAVs, monitor): one tick, with everything a UAV needs for it (the camera frames
// and the team's states ride inside, docs/architecture.md says why).
struct ClockSample {
  std::string mission_id;
  Tick tick = 0;
  double time = 0.0;
  bool finished = false;                 // the mission is over
  std::uint64_t barrier_timeouts = 0;    // lockstep: ticks that went on without some UAV, so far
  std::vector<UavState> states;          // the live UAVs' states the world used, by id
  std::vector<CameraFrame> frames;       // what each of them saw at this tick
  // What the world dropped so far, by reason (common/nodes/trust.hpp): the report shows it.
  std::map<std::string, std::int64_t> dropped;

  bool operator==(const ClockSample&) const = default;
};

// uav_state (UAV -> world, team, monitor; keyed by UAV id; its writer's liveliness is watched).
struct StateSample {
  std::string mission_id;     // empty before the UAV has a mission
  std::uint64_t session = 0;  // random per process: tells a second process flying the same id
  UavState state;

  bool operator==(const StateSample&) const = default;
};

// team_belief (UAV -> team, monitor; keyed by UAV id; durable, periodic).
struct BeliefSample {
  std::string mission_id;
  BeliefSnapshot snapshot;
  // What this UAV dropped so far, by reason, and what it noticed about itself (another writer
  // with its id): the report shows both (common/nodes/trust.hpp).
  std::map<std::string, std::int64_t> dropped;
  std::map<std::string, std::int64_t> faults;

  bool operator==(const BeliefSample&) const = default;
};

// target_truth (world -> monitor): every target's ground truth at one tick.
struct TruthSample {
  std::string mission_id;
  Tick tick = 0;
  double time = 0.0;
  std::vector<TargetTruth> targets;  // sorted by target id

  bool operator==(const TruthSample&) const = default;
};

}  // namespace uavcov
