// Uneven terrain in a mission: targets ride the surface, (21) is enforced before anything flies,
// and when (22) fails the report counts the moments the terrain hid a target in a footprint.
#include "mission_runner.hpp"
#include "paper_analysis.hpp"
#include "procedural_terrain.hpp"
#include "report_files.hpp"
#include "terrain_factory.hpp"
#include "test_support.hpp"
#include "world_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uavcov {
namespace {

Scenario procedural_scenario(double max_height) {
  Scenario s = test::paper_scenario(Algorithm::single_uav, 30.0);
  s.uavs = {test::uav_at(1, Vec2(50.0, 50.0))};
  s.targets = {test::stationary_target(1, Vec2(20.0, 30.0))};
  s.terrain.kind = TerrainKind::procedural;
  s.terrain.seed = 4;
  s.terrain.hills = 6;
  s.terrain.max_height = max_height;
  return s;
}

// Flat ground with walls one node wide and 12 m high every 10 m along x: slopes of 85 deg
// break (22) (limit 45 deg), while Z = 20 >= 12 + 5 keeps (21).
std::shared_ptr<const GridTerrain> walls() {
  std::vector<float> h;
  for (int j = 0; j <= 100; ++j) {
    for (int i = 0; i <= 100; ++i) h.push_back(i % 10 == 0 ? 12.0f : 0.0f);
  }
  return std::make_shared<GridTerrain>(101, 101, Vec2::Zero(), 1.0, std::move(h));
}

TEST(TerrainMission, TargetsRideTheSurface) {
  const Scenario s = procedural_scenario(4.0);
  const auto terrain = make_terrain(s);
  const WorldSim world(s, terrain);
  const TargetTruth t = world.truth(0).front();
  EXPECT_DOUBLE_EQ(t.position.z(), terrain->height(t.position.head<2>()));
  EXPECT_GT(terrain->max_height(), 0.0);
}

TEST(TerrainMission, RefusesToFlyBelowCondition21) {
  // GIVEN hills of 16 m, Z_safe 5 m and Z = 20 m: 20 < 16 + 5
  const Scenario s = procedural_scenario(16.0);
  const auto terrain = make_terrain(s);  // building the terrain is fine (uavcov check does it)
  EXPECT_FALSE(terrain_conditions(s, *terrain).condition_21);
  // THEN the world refuses, naming (21) and the numbers
  try {
    WorldSim world(s, terrain);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("refusing to fly"), std::string::npos) << m;
    EXPECT_NE(m.find("Z = 20.00 m is below Z_max + Z_safe = 16.00 + 5.00 = 21.00 m (condition (21))"),
              std::string::npos)
        << m;
  }
  EXPECT_THROW(run_in_process(s, terrain), std::runtime_error);
  EXPECT_THROW(make_flight_terrain(s), std::runtime_error);
  // and at exactly Z = Z_max + Z_safe it flies
  Scenario ok = s;
  ok.camera.altitude = 21.0;
  EXPECT_NO_THROW(make_flight_terrain(ok));
}

TEST(TerrainMission, OcclusionIsCountedWhenCondition22Fails) {
  // GIVEN targets between the walls and one UAV hunting them
  Scenario s = test::paper_scenario(Algorithm::single_uav, 120.0);
  s.uavs = {test::uav_at(1, Vec2(50.0, 50.0))};
  s.targets = {test::stationary_target(1, Vec2(25.0, 20.0)),
               test::stationary_target(2, Vec2(75.0, 80.0)),
               test::stationary_target(3, Vec2(15.0, 85.0))};
  const auto terrain = walls();
  const TerrainConditions c = terrain_conditions(s, *terrain);
  ASSERT_TRUE(c.condition_21);
  ASSERT_FALSE(c.condition_22);
  // WHEN the mission runs (it does: only (21) stops a mission)
  const MissionReport r = run_in_process(s, terrain);
  // THEN the report counts the hidden moments, per target and in total, and writes them
  EXPECT_GT(r.occluded_moments, 0);
  std::int64_t sum = 0;
  for (const TargetReport& t : r.targets) sum += t.occluded_ticks;
  EXPECT_EQ(r.occluded_moments, sum);
  EXPECT_NE(report_json(r).find("\"occluded_moments\": " + std::to_string(r.occluded_moments)),
            std::string::npos);
  EXPECT_NE(report_markdown(r).find("| moments hidden by the terrain (tick, target) | " +
                                    std::to_string(r.occluded_moments) + " |"),
            std::string::npos);
}

TEST(TerrainMission, NothingIsHiddenWhenCondition22Holds) {
  Scenario s = procedural_scenario(4.0);
  s.duration = 120.0;
  s.targets.push_back(test::stationary_target(2, Vec2(80.0, 70.0)));
  const auto terrain = make_terrain(s);
  ASSERT_TRUE(terrain_conditions(s, *terrain).condition_22);
  const MissionReport r = run_in_process(s, terrain);
  EXPECT_EQ(r.occluded_moments, 0);
  EXPECT_GT(r.targets.front().truth.visits, 0);
}

}  // namespace
}  // namespace uavcov
