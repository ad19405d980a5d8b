#pragma once
// How a bus reader converts and validates each topic's samples, one overload per wire type: the
// mission and the terrain need no expectations, the rest check against the reader's mission.
// DdsBus and `uavcov replay` (tools/record) both read through these, so a replayed sample is
// dropped or kept exactly as it was on the bus.
#include "terrain_wire.hpp"
#include "wire_convert.hpp"

#include <optional>
#include <string>

namespace uavcov::wire {

inline std::optional<MissionSample> read_sample(const Mission& w, const Expectations&,
                                                std::string* why) {
  return from_wire(w, why);
}
inline std::optional<TerrainSample> read_sample(const TerrainGrid& w, const Expectations&,
                                                std::string* why) {
  return from_wire(w, why);
}
template <typename Wire>
auto read_sample(const Wire& w, const Expectations& e, std::string* why) {
  return from_wire(w, e, why);
}

}  // namespace uavcov::wire
