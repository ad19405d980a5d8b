#pragma once
// Builds the terrain a scenario names.
#include "scenario.hpp"
#include "terrain.hpp"

#include <memory>

namespace uavcov {

// @throws std::runtime_error with the file and what is wrong when the terrain cannot be built
// (unreadable file, grid that does not cover the region, NODATA over the region).
std::shared_ptr<const Terrain> make_terrain(const Scenario& scenario);

// make_terrain for a mission about to fly: also refuses an altitude that breaks (21).
// @throws std::runtime_error as make_terrain, or require_condition_21's refusal.
std::shared_ptr<const Terrain> make_flight_terrain(const Scenario& scenario);

}  // namespace uavcov
