#pragma once
// A generated landscape of hills and ridges, for scenarios that want uneven ground without a
// elevation file (the paper's figures 10 and 11 do not publish theirs).
#include "grid_terrain.hpp"
#include "scenario.hpp"

namespace uavcov {

// Hills (round Gaussian bumps, radius about spec.hill_radius) and ridges (long narrow bumps
// along a segment) placed from spec.seed alone, summed on a grid of spec.resolution that covers
// the region, then scaled so that the highest node is exactly spec.max_height. The same spec
// and region give the same floats on every run and in every process.
// @throws std::runtime_error when the grid would exceed kMaxGridNodes.
GridTerrain generate_procedural_terrain(const TerrainSpec& spec, const RegionSpec& region);

}  // namespace uavcov
