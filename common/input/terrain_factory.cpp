#include "terrain_factory.hpp"

#include "elevation_raster.hpp"
#include "grid_terrain.hpp"
#include "paper_analysis.hpp"
#include "procedural_terrain.hpp"

#include <stdexcept>

namespace uavcov {

std::shared_ptr<const Terrain> make_terrain(const Scenario& scenario) {
  const TerrainSpec& spec = scenario.terrain;
  switch (spec.kind) {
    case TerrainKind::flat:
      return std::make_shared<FlatTerrain>();
    case TerrainKind::procedural:
      try {
        return std::make_shared<GridTerrain>(generate_procedural_terrain(spec, scenario.region));
      } catch (const std::exception& e) {
        throw std::runtime_error(scenario.source_path + ": " + e.what());
      }
    case TerrainKind::grid_file:
      // The readers' messages already name the file (and the line for .asc).
      return std::make_shared<GridTerrain>(grid_for_region(
          read_elevation_file(spec.file), scenario.region, spec.height_scale, spec.height_offset));
  }
  throw std::runtime_error(scenario.source_path + ": terrain kind '" + to_string(spec.kind) +
                           "' is not available in this build");
}

std::shared_ptr<const Terrain> make_flight_terrain(const Scenario& scenario) {
  auto terrain = make_terrain(scenario);
  require_condition_21(scenario, *terrain);
  return terrain;
}

}  // namespace uavcov
