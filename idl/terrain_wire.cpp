#include "terrain_wire.hpp"

#include "grid_terrain.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavcov::wire {

TerrainGrid to_wire(const TerrainSample& sample) {
  const Terrain& terrain = *sample.terrain;
  TerrainGrid grid;
  grid.mission_id(sample.mission_id);
  grid.kind(static_cast<std::uint8_t>(sample.kind));
  // Any uneven terrain is a GridTerrain (terrain_factory.cpp); the floats go out as they are, so
  // every receiver rebuilds the very surface the world's camera uses.
  if (const auto* g = dynamic_cast<const GridTerrain*>(&terrain)) {
    grid.columns(static_cast<std::uint32_t>(g->columns()));
    grid.rows(static_cast<std::uint32_t>(g->rows()));
    grid.origin_x_m(g->origin().x());
    grid.origin_y_m(g->origin().y());
    grid.cell_m(g->cell());
    grid.heights_m(g->heights());
  } else if (sample.kind != TerrainKind::flat) {
    throw std::logic_error(std::string("to_wire: a ") + to_string(sample.kind) +
                           " terrain that is not a height grid");
  }
  return grid;
}

namespace {

std::shared_ptr<const Terrain> grid_from_wire(const TerrainGrid& grid, std::string* why) {
  const auto reject = [&](const std::string& reason) -> std::shared_ptr<const Terrain> {
    if (why != nullptr) *why = reason;
    return nullptr;
  };
  if (grid.kind() == static_cast<std::uint8_t>(TerrainKind::flat)) {
    if (!grid.heights_m().empty() || grid.columns() != 0 || grid.rows() != 0) {
      return reject("a flat terrain must carry no grid");
    }
    return std::make_shared<FlatTerrain>();
  }
  // Checked here, with the wire's unsigned sizes, before GridTerrain's own checks see ints.
  const std::uint64_t nodes = static_cast<std::uint64_t>(grid.columns()) * grid.rows();
  if (grid.columns() < 2 || grid.rows() < 2 || nodes > kMaxGridNodes) {
    return reject("a grid of " + std::to_string(grid.columns()) + " x " +
                  std::to_string(grid.rows()) + " nodes (needs 2 x 2 to " +
                  std::to_string(kMaxGridNodes) + " nodes)");
  }
  if (grid.heights_m().size() != nodes) {
    return reject(std::to_string(grid.columns()) + " x " + std::to_string(grid.rows()) +
                  " nodes but " + std::to_string(grid.heights_m().size()) + " heights");
  }
  if (!(std::isfinite(grid.cell_m()) && grid.cell_m() > 0.0)) {
    return reject("cell size " + std::to_string(grid.cell_m()) + " m is not positive");
  }
  if (!std::isfinite(grid.origin_x_m()) || !std::isfinite(grid.origin_y_m())) {
    return reject("the grid origin is not finite");
  }
  for (float h : grid.heights_m()) {
    if (!std::isfinite(h)) return reject("the grid holds a non-finite height");
  }
  try {
    return std::make_shared<GridTerrain>(static_cast<int>(grid.columns()),
                                         static_cast<int>(grid.rows()),
                                         uavcov::Vec2(grid.origin_x_m(), grid.origin_y_m()),
                                         grid.cell_m(),
                                         grid.heights_m());
  } catch (const std::invalid_argument& e) {
    return reject(e.what());
  }
}

}  // namespace

std::optional<TerrainSample> from_wire(const TerrainGrid& grid, std::string* why) {
  const std::optional<TerrainKind> kind = enum_from_number<TerrainKind>(grid.kind());
  if (!kind) {
    if (why != nullptr) *why = "terrain kind " + std::to_string(grid.kind()) + " is unknown";
    return std::nullopt;
  }
  auto terrain = grid_from_wire(grid, why);
  if (!terrain) return std::nullopt;
  return TerrainSample{grid.mission_id(), *kind, std::move(terrain)};
}

}  // namespace uavcov::wire
