#pragma once
// The terrain on its durable topic: the world sends the grid it simulates with, and every
// receiver rebuilds exactly that grid (same floats), so that a monitor's coverage count and a
// UAV's prediction of what it will see agree with the world's camera.
#include "samples.hpp"
#include "terrain.hpp"
#include "uavcov.h"

#include <memory>
#include <optional>
#include <string>

namespace uavcov::wire {

TerrainGrid to_wire(const TerrainSample& sample);

// Malformed grids (sizes that do not match, non-finite heights, absurd cells) give no terrain
// and a reason.
std::optional<TerrainSample> from_wire(const TerrainGrid& grid, std::string* why);

}  // namespace uavcov::wire
