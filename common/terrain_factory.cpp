#include "terrain_factory.hpp"

#include <stdexcept>

namespace uavcov {

std::shared_ptr<const Terrain> make_terrain(const Scenario& scenario) {
  switch (scenario.terrain.kind) {
    case TerrainKind::flat:
      return std::make_shared<FlatTerrain>();
    case TerrainKind::procedural:
    case TerrainKind::grid_file:
      break;
  }
  throw std::runtime_error(scenario.source_path + ": terrain kind '" +
                           to_string(scenario.terrain.kind) + "' is not available in this build");
}

}  // namespace uavcov
