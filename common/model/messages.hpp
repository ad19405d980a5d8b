#pragma once
// What the parts of a mission tell each other, as plain structs. The DDS executables convert
// these to and from the wire types in idl/; the in-process runner passes them directly.
#include "enum_table.hpp"
#include "types.hpp"

#include <cstdint>
#include <vector>

namespace uavcov {

// One measurement of a target by a UAV's camera.
struct Observation {
  TargetId target = 0;
  double time = 0.0;             // s, sim time of the measurement
  Vec2 position = Vec2::Zero();  // measured, m
  Vec2 velocity = Vec2::Zero();  // measured (error up to epsilon), m/s

  bool operator==(const Observation&) const = default;
};

// What one UAV's camera saw at one tick (world -> that UAV).
struct CameraFrame {
  UavId uav = 0;
  Tick tick = 0;
  double time = 0.0;
  std::vector<Observation> seen;
  std::int32_t occluded = 0;  // targets inside the footprint that the terrain hid

  bool operator==(const CameraFrame&) const = default;
};

enum class UavMode : std::uint8_t {
  idle = 0,        // no eligible pursuit target: hovering
  pursuing = 1,    // flying the guidance law towards the pursuit target
  avoiding = 2,    // yielding to a teammate with a smaller id within d_safe
  coverage = 3,    // flying the boustrophedon baseline
  no_world = 4,    // the world (camera and clock) is silent: holding position
  searching = 5,   // looking for a target that was not where it was predicted (pursuit 0: helping
                   // a teammate look for its own, navigation/team_search.hpp)
};
template <>
struct EnumTable<UavMode> {
  static constexpr std::array table = {
      EnumName<UavMode>{UavMode::idle, "idle"},
      EnumName<UavMode>{UavMode::pursuing, "pursuing"},
      EnumName<UavMode>{UavMode::avoiding, "avoiding"},
      EnumName<UavMode>{UavMode::coverage, "coverage"},
      EnumName<UavMode>{UavMode::no_world, "no_world"},
      EnumName<UavMode>{UavMode::searching, "searching"},
  };
};

// A UAV's state (UAV -> world, monitor, team). Sent in answer to camera frame k: the pose is
// the one at tick k + 1, and `observed` carries what the UAV saw in frame k, so that teammates
// learn it one tick later without a second message.
struct UavState {
  UavId uav = 0;
  Tick tick = 0;                 // tick of the pose
  double time = 0.0;             // s
  Vec2 position = Vec2::Zero();  // m
  Vec2 heading{1.0, 0.0};        // unit
  double speed = 0.0;            // v applied over the last interval, m/s
  double turn_rate = 0.0;        // signed |u|, rad/s
  TargetId pursuit = 0;          // 0: none
  double pursuit_since = 0.0;    // s, when the pursuit target was chosen
  UavMode mode = UavMode::idle;
  std::vector<Observation> observed;
  // The rollout team's agreed split of the targets (navigation/team_partition.hpp), sent by its
  // proposer only: the owner UAV id of every target of the briefing, in target id order (0:
  // nobody's). Empty from every other UAV, and with the other algorithms.
  std::vector<UavId> partition;
  // States this UAV has written, each tick's counted once (a state sent again keeps its
  // number): a receiver tells the states it missed from the ticks its sender skipped.
  std::uint64_t sequence = 0;

  bool operator==(const UavState&) const = default;
};

// One target in a UAV's belief: the freshest measurement the team has of it.
struct TargetBeliefEntry {
  TargetId target = 0;
  double last_seen = 0.0;  // s: the last time any UAV of the team saw it (or the briefing)
  Observation measurement;  // the measurement that last_seen refers to
  UavId observer = 0;       // 0: the mission briefing

  bool operator==(const TargetBeliefEntry&) const = default;
};

// Bins of LinkReceipt::age_ticks: ages 0 ... kAgeBins - 2 ticks, and the last bin for all older.
inline constexpr std::size_t kAgeBins = 32;

// What one UAV measured of the states one teammate sent it (the directed link from -> this
// UAV), counted from the first state received: what reached its decisions, after the network
// and the scenario's link model.
struct LinkReceipt {
  UavId from = 0;
  std::uint64_t first_sequence = 0;   // of the first state received
  std::uint64_t newest_sequence = 0;  // of the newest state received
  std::uint64_t received = 0;         // distinct states received
  std::int64_t longest_outage = 0;    // ticks: the longest wait for a new state
  // [a]: own ticks at which the newest state received was a ticks old (see kAgeBins).
  std::vector<std::uint32_t> age_ticks;

  bool operator==(const LinkReceipt&) const = default;
};

// A periodic snapshot of a UAV's whole belief (UAV -> team, monitor), so that a teammate that
// missed messages or joined late resynchronises.
struct BeliefSnapshot {
  UavId uav = 0;
  double time = 0.0;
  std::vector<TargetBeliefEntry> targets;
  std::vector<LinkReceipt> links;  // what this UAV received from each teammate so far

  bool operator==(const BeliefSnapshot&) const = default;
};

// Ground truth of one target at one tick (world -> monitor).
struct TargetTruth {
  TargetId target = 0;
  Tick tick = 0;
  double time = 0.0;
  Vec3 position = Vec3::Zero();  // on the ground, m
  Vec2 velocity = Vec2::Zero();  // m/s

  bool operator==(const TargetTruth&) const = default;
};

inline const char* to_string(UavMode mode) { return enum_name(mode); }

}  // namespace uavcov
