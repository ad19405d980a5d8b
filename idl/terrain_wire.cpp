#include "terrain_wire.hpp"

namespace uavcov::wire {

TerrainGrid terrain_to_wire(const Terrain& /*terrain*/, const Scenario& scenario,
                            const std::string& mission_id) {
  TerrainGrid grid;
  grid.mission_id(mission_id);
  grid.kind(static_cast<std::uint8_t>(scenario.terrain.kind));
  return grid;
}

std::shared_ptr<const Terrain> terrain_from_wire(const TerrainGrid& grid, std::string* why) {
  if (grid.kind() == static_cast<std::uint8_t>(TerrainKind::flat)) {
    return std::make_shared<FlatTerrain>();
  }
  if (why != nullptr) *why = "terrain kind " + std::to_string(grid.kind()) + " is not supported";
  return nullptr;
}

}  // namespace uavcov::wire
