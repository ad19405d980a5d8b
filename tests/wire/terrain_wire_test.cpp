// The terrain on the wire: what the world sends is the grid every receiver rebuilds, float for
// float, and a malformed grid is refused with a reason.
#include "grid_terrain.hpp"
#include "procedural_terrain.hpp"
#include "terrain_wire.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace uavcov {
namespace {

// The sample the world sends for a terrain it holds.
TerrainSample sample_of(const Terrain& terrain, TerrainKind kind, const std::string& mission) {
  return {mission, kind, std::shared_ptr<const Terrain>(&terrain, [](const Terrain*) {})};
}

Scenario procedural(double resolution) {
  Scenario s;
  s.terrain.kind = TerrainKind::procedural;
  s.terrain.seed = 11;
  s.terrain.hills = 7;
  s.terrain.ridges = 2;
  s.terrain.max_height = 5.0;
  s.terrain.resolution = resolution;
  return s;
}

TEST(TerrainWire, GridRoundTripsExactly) {
  const Scenario s = procedural(0.5);
  const GridTerrain sent = generate_procedural_terrain(s.terrain, s.region);
  const wire::TerrainGrid grid = wire::to_wire(sample_of(sent, s.terrain.kind, "mission-1"));
  EXPECT_EQ(grid.mission_id(), "mission-1");
  EXPECT_EQ(grid.kind(), static_cast<std::uint8_t>(TerrainKind::procedural));
  EXPECT_EQ(grid.columns(), 201u);
  EXPECT_EQ(grid.rows(), 201u);
  std::string why;
  const auto received = wire::from_wire(grid, &why);
  ASSERT_TRUE(received) << why;
  EXPECT_EQ(received->mission_id, "mission-1");
  EXPECT_EQ(received->kind, TerrainKind::procedural);
  const auto* g = dynamic_cast<const GridTerrain*>(received->terrain.get());
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->columns(), sent.columns());
  EXPECT_EQ(g->rows(), sent.rows());
  EXPECT_EQ(g->origin(), sent.origin());
  EXPECT_EQ(g->cell(), sent.cell());
  EXPECT_EQ(g->heights(), sent.heights());
  EXPECT_EQ(g->max_height(), sent.max_height());
  EXPECT_EQ(g->max_slope_angle(), sent.max_slope_angle());
  // Same surface, same answers: heights and line of sight agree bit for bit.
  for (int k = 0; k < 200; ++k) {
    const Vec2 p(0.37 * k, 100.0 - 0.41 * k);
    EXPECT_EQ(g->height(p), sent.height(p));
    const Vec3 eye(p.x(), 100.0 - p.y(), 20.0), target(p.x(), p.y(), sent.height(p));
    EXPECT_EQ(g->line_of_sight(eye, target), sent.line_of_sight(eye, target));
  }
}

TEST(TerrainWire, LargeGridFitsTheTopic) {
  // fig11.yaml's 1001 x 1001 grid: 4 MB of floats, under the 8 MB message limit.
  const Scenario s = procedural(0.1);
  const GridTerrain sent = generate_procedural_terrain(s.terrain, s.region);
  const wire::TerrainGrid grid = wire::to_wire(sample_of(sent, s.terrain.kind, "m"));
  EXPECT_EQ(grid.heights_m().size(), 1001u * 1001u);
  std::string why;
  const auto received = wire::from_wire(grid, &why);
  ASSERT_TRUE(received) << why;
  EXPECT_EQ(dynamic_cast<const GridTerrain&>(*received->terrain).heights(), sent.heights());
}

TEST(TerrainWire, FlatTravelsWithoutAGrid) {
  Scenario s;
  const wire::TerrainGrid grid = wire::to_wire(sample_of(FlatTerrain(), s.terrain.kind, "m"));
  EXPECT_TRUE(grid.heights_m().empty());
  std::string why;
  const auto received = wire::from_wire(grid, &why);
  ASSERT_TRUE(received) << why;
  EXPECT_EQ(received->terrain->max_height(), 0.0);
  EXPECT_TRUE(received->terrain->line_of_sight(Vec3(0, 0, 20), Vec3(10, 0, 0)));
}

TEST(TerrainWire, MalformedGridsAreRefusedWithAReason) {
  const Scenario s = procedural(5.0);
  const GridTerrain sent = generate_procedural_terrain(s.terrain, s.region);
  const wire::TerrainGrid good = wire::to_wire(sample_of(sent, s.terrain.kind, "m"));
  struct Case {
    const char* name;
    void (*spoil)(wire::TerrainGrid&);
    const char* reason;
  };
  const Case cases[] = {
      {"short", [](wire::TerrainGrid& g) { g.heights_m().pop_back(); }, "heights"},
      {"one column", [](wire::TerrainGrid& g) { g.columns(1); }, "needs 2 x 2"},
      {"huge", [](wire::TerrainGrid& g) { g.columns(4000000000u); }, "needs 2 x 2"},
      {"zero cell", [](wire::TerrainGrid& g) { g.cell_m(0.0); }, "not positive"},
      {"nan cell", [](wire::TerrainGrid& g) { g.cell_m(std::nan("")); }, "not positive"},
      {"inf origin",
       [](wire::TerrainGrid& g) { g.origin_x_m(std::numeric_limits<double>::infinity()); },
       "origin"},
      {"nan height", [](wire::TerrainGrid& g) { g.heights_m()[3] = std::nanf(""); }, "non-finite"},
      {"unknown kind", [](wire::TerrainGrid& g) { g.kind(9); }, "unknown"},
      {"flat with grid", [](wire::TerrainGrid& g) { g.kind(0); }, "no grid"},
  };
  for (const Case& c : cases) {
    wire::TerrainGrid bad = good;
    c.spoil(bad);
    std::string why;
    EXPECT_FALSE(wire::from_wire(bad, &why)) << c.name;
    EXPECT_NE(why.find(c.reason), std::string::npos) << c.name << ": " << why;
  }
}

}  // namespace
}  // namespace uavcov
