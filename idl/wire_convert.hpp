#pragma once
// The one place where wire types (generated from uavcov.idl) and domain types (common/) meet.
// Every from_wire validates: a sample that is malformed (NaN, infinite, out of range, unknown
// id, enumeration out of range, oversized) yields no value and a reason, and the caller counts
// and drops it. Nothing from the bus is trusted.
#include "messages.hpp"
#include "mission.hpp"
#include "samples.hpp"
#include "uavcov.h"

#include <optional>
#include <string>
#include <vector>

namespace uavcov::wire {

// What a receiver checks samples against: the mission it flies (unknown ids are malformed).
struct Expectations {
  const uavcov::Mission* mission = nullptr;
  // Not 0: a clock's frames of other UAVs are checked only for their id and tick and left out of
  // the ClockSample (bus::ReaderOptions::only_frame_of).
  UavId only_frame_of = 0;
};

wire::Mission to_wire(const MissionSample& m);
// The mission as the UAV may know it (as_briefed): paths only when the scenario says they are
// known.
std::optional<MissionSample> from_wire(const wire::Mission& m, std::string* why);

wire::CameraFrame to_wire(const uavcov::CameraFrame& f);
std::optional<uavcov::CameraFrame> from_wire(const wire::CameraFrame& f, const Expectations& e,
                                             std::string* why);

wire::Clock to_wire(const ClockSample& c);
// Also checks the tick is consistent: frames of this tick, at most one state and frame per UAV.
// With e.only_frame_of, only that UAV's frame is converted (the others' observations unchecked).
std::optional<ClockSample> from_wire(const wire::Clock& c, const Expectations& e, std::string* why);

wire::UavState to_wire(const StateSample& s);
std::optional<StateSample> from_wire(const wire::UavState& s, const Expectations& e,
                                     std::string* why);

wire::BeliefSnapshot to_wire(const BeliefSample& b);
std::optional<BeliefSample> from_wire(const wire::BeliefSnapshot& b, const Expectations& e,
                                      std::string* why);

wire::TruthFrame to_wire(const TruthSample& t);
// Sorted by target id; one row per target of the mission (when e.mission is set), no duplicates.
std::optional<TruthSample> from_wire(const wire::TruthFrame& f, const Expectations& e,
                                     std::string* why);

}  // namespace uavcov::wire
