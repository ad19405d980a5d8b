#pragma once
// Builds the terrain a scenario names.
#include "scenario.hpp"
#include "terrain.hpp"

#include <memory>

namespace uavcov {

// @throws std::runtime_error with the file and what is wrong when the terrain cannot be built
// (unreadable file, grid that does not cover the region).
std::shared_ptr<const Terrain> make_terrain(const Scenario& scenario);

}  // namespace uavcov
