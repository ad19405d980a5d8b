// GridTerrain: bilinear heights, Z_max and alpha_0 on grids with known answers, and the exact
// line of sight (ridges block, thin ridges are never skipped, (22) means nothing is hidden).
#include "camera.hpp"
#include "counter_rng.hpp"
#include "grid_terrain.hpp"
#include "procedural_terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace uavcov {
namespace {

// Heights f(x, y) sampled at the nodes of a grid from `origin` with `cell`.
GridTerrain sampled(int columns, int rows, double cell, const std::function<double(double, double)>& f,
                    const Vec2& origin = Vec2::Zero()) {
  std::vector<float> h;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      h.push_back(static_cast<float>(f(origin.x() + i * cell, origin.y() + j * cell)));
    }
  }
  return GridTerrain(columns, rows, origin, cell, std::move(h));
}

// Flat ground at 0 with one wall one node wide at x = 50 (cell 1 m): the surface is a tent of
// base 2 m, the thinnest obstacle a grid can hold.
GridTerrain thin_ridge(double wall_height) {
  return sampled(101, 101, 1.0, [&](double x, double) { return x == 50.0 ? wall_height : 0.0; });
}

// Uniform in [lo, hi) from counter draws, so the random rays are the same on every run.
double uniform(std::uint64_t k, std::uint64_t field, double lo, double hi) {
  return lo + (hi - lo) * unit_uniform(hash_counter(42, {k, field}));
}

TEST(GridTerrain, BilinearBetweenNodesAndClampedOutside) {
  // GIVEN one cell with corners h00 = 0, h10 = 1, h01 = 2, h11 = 4, cell 2 m, origin (10, 20)
  const GridTerrain g(2, 2, Vec2(10.0, 20.0), 2.0, {0.0f, 1.0f, 2.0f, 4.0f});
  // THEN nodes are exact, the centre is the mean, and h(u, v) = u + 2 v + u v inside
  EXPECT_DOUBLE_EQ(g.height(Vec2(10.0, 20.0)), 0.0);
  EXPECT_DOUBLE_EQ(g.height(Vec2(12.0, 22.0)), 4.0);
  EXPECT_DOUBLE_EQ(g.height(Vec2(11.0, 21.0)), 1.75);
  const double u = 0.25, v = 0.75;
  EXPECT_DOUBLE_EQ(g.height(Vec2(10.0 + 2.0 * u, 20.0 + 2.0 * v)), u + 2.0 * v + u * v);
  // Outside, the edges extend: west of the grid at y = 21 is the x = 10 edge's value, 1.
  EXPECT_DOUBLE_EQ(g.height(Vec2(-50.0, 21.0)), 1.0);
  EXPECT_DOUBLE_EQ(g.height(Vec2(100.0, 100.0)), 4.0);
  EXPECT_DOUBLE_EQ(g.max_height(), 4.0);
}

TEST(GridTerrain, PlaneHasItsHeightsAndSlopeEverywhere) {
  // A plane is reproduced exactly by bilinear patches; its slope is atan(|grad|) = atan(0.5).
  const auto plane = [](double x, double y) { return 0.3 * x + 0.4 * y; };
  const GridTerrain g = sampled(21, 11, 0.5, plane);
  EXPECT_NEAR(g.max_slope_angle(), std::atan(0.5), 1e-6);
  EXPECT_NEAR(g.max_height(), plane(10.0, 5.0), 1e-5);
  for (std::uint64_t k = 0; k < 100; ++k) {
    const Vec2 p(uniform(k, 0, 0.0, 10.0), uniform(k, 1, 0.0, 5.0));
    EXPECT_NEAR(g.height(p), plane(p.x(), p.y()), 1e-5);
  }
}

TEST(GridTerrain, PyramidHasItsApexAndFaceSlope) {
  // A diamond pyramid h = 10 - 0.8 (|x - 5| + |y - 5|): every cell is planar with gradient
  // (+-0.8, +-0.8), so alpha0 = atan(0.8 sqrt 2) and Z_max = 10 at the apex node.
  const GridTerrain g =
      sampled(11, 11, 1.0, [](double x, double y) { return 10.0 - 0.8 * (std::abs(x - 5.0) + std::abs(y - 5.0)); });
  EXPECT_DOUBLE_EQ(g.max_height(), 10.0);
  EXPECT_NEAR(g.max_slope_angle(), std::atan(0.8 * std::sqrt(2.0)), 1e-6);
  EXPECT_NEAR(g.height(Vec2(5.5, 5.0)), 9.6, 1e-6);
}

TEST(GridTerrain, SteepestSlopeOfABilinearPatchIsAtACorner) {
  // One twisted cell, h = u v (cell 1): gradient (v, u), steepest |(1, 1)| at the far corner.
  const GridTerrain g(2, 2, Vec2::Zero(), 1.0, {0.0f, 0.0f, 0.0f, 1.0f});
  EXPECT_NEAR(g.max_slope_angle(), std::atan(std::sqrt(2.0)), 1e-12);
}

TEST(GridTerrain, RejectsMalformedGrids) {
  EXPECT_THROW(GridTerrain(1, 5, Vec2::Zero(), 1.0, std::vector<float>(5, 0.0f)), std::invalid_argument);
  EXPECT_THROW(GridTerrain(2, 2, Vec2::Zero(), 1.0, std::vector<float>(3, 0.0f)), std::invalid_argument);
  EXPECT_THROW(GridTerrain(2, 2, Vec2::Zero(), 0.0, std::vector<float>(4, 0.0f)), std::invalid_argument);
  EXPECT_THROW(GridTerrain(2, 2, Vec2::Zero(), 1.0, {0.0f, NAN, 0.0f, 0.0f}), std::invalid_argument);
  EXPECT_THROW(GridTerrain(2000, 2000, Vec2::Zero(), 1.0, std::vector<float>(4000000, 0.0f)),
               std::invalid_argument);
}

TEST(GridTerrain, RidgeBetweenUavAndTargetBlocksTheView) {
  // GIVEN a 12 m wall at x = 50, a UAV at 20 m over x = 40 and a target on the ground at x = 58
  const GridTerrain g = thin_ridge(12.0);
  const Vec3 uav(40.0, 50.0, 20.0);
  const Vec3 target(58.0, 50.0, 0.0);
  // THEN the ray, at 8.9 m over the wall, is blocked; over a lower wall (8 m) it is clear
  EXPECT_FALSE(g.line_of_sight(uav, target));
  EXPECT_TRUE(thin_ridge(8.0).line_of_sight(uav, target));
  // and a target on the UAV's side of the wall is seen
  EXPECT_TRUE(g.line_of_sight(uav, Vec3(45.0, 50.0, 0.0)));
  // The camera says the same: inside the 20 m footprint, but occluded.
  const Sighting s = camera_sighting(CameraSpec{}, g, uav.head<2>(), target);
  EXPECT_TRUE(s.in_footprint);
  EXPECT_TRUE(s.occluded);
}

TEST(GridTerrain, OneCellThickRidgeIsNeverSkipped) {
  // Random rays crossing a one-node wall (10 m) at random angles, each passing x = 50 below its
  // top: every one must be blocked. A sampler stepping more than a cell would miss many.
  const GridTerrain g = thin_ridge(10.0);
  int rays = 0;
  for (std::uint64_t k = 0; rays < 5000; ++k) {
    const Vec2 a(uniform(k, 0, 0.0, 49.9), uniform(k, 1, 0.0, 100.0));
    const Vec2 b(uniform(k, 2, 50.1, 100.0), uniform(k, 3, 0.0, 100.0));
    const double t = (50.0 - a.x()) / (b.x() - a.x());
    const double z_at_wall = uniform(k, 4, 0.0, 9.99);
    const double za = uniform(k, 5, 0.0, 30.0);
    const double zb = za + (z_at_wall - za) / t;
    if (zb < 0.0) continue;  // the far end would be under the flat ground
    ++rays;
    const Vec3 from(a.x(), a.y(), za), to(b.x(), b.y(), zb);
    ASSERT_FALSE(g.line_of_sight(from, to)) << "ray " << k << " skipped the ridge";
    ASSERT_FALSE(g.line_of_sight(to, from)) << "reversed ray " << k << " skipped the ridge";
  }
  // Rays through the wall's nodes and along the diagonal of cells are blocked too.
  EXPECT_FALSE(g.line_of_sight(Vec3(40.0, 40.0, 5.0), Vec3(60.0, 60.0, 5.0)));
  EXPECT_FALSE(g.line_of_sight(Vec3(49.0, 10.0, 5.0), Vec3(51.0, 12.0, 5.0)));
  // and a ray high over it is clear
  EXPECT_TRUE(g.line_of_sight(Vec3(40.0, 40.0, 10.5), Vec3(60.0, 60.0, 10.5)));
}

TEST(GridTerrain, ExactLineOfSightAgreesWithADenseSampler) {
  // Against a sampler at 1/200 of a cell, on rays that are not within 5 cm of grazing.
  TerrainSpec spec;
  spec.seed = 3;
  spec.hills = 8;
  spec.ridges = 3;
  spec.max_height = 12.0;
  spec.hill_radius = 10.0;
  spec.resolution = 1.0;
  const GridTerrain g = generate_procedural_terrain(spec, RegionSpec{});
  int blocked = 0, clear = 0;
  for (std::uint64_t k = 0; k < 400; ++k) {
    const Vec3 a(uniform(k, 10, 0.0, 100.0), uniform(k, 11, 0.0, 100.0), uniform(k, 12, 0.0, 16.0));
    const Vec3 b(uniform(k, 13, 0.0, 100.0), uniform(k, 14, 0.0, 100.0), uniform(k, 15, 0.0, 16.0));
    const int steps = static_cast<int>((b - a).head<2>().norm() * 200.0) + 1;
    double clearance = 1e9;
    for (int s = 0; s <= steps; ++s) {
      const Vec3 p = a + (b - a) * (static_cast<double>(s) / steps);
      clearance = std::min(clearance, p.z() - g.height(p.head<2>()));
    }
    if (std::abs(clearance) < 0.05) continue;
    const bool sampled_clear = clearance > 0.0;
    EXPECT_EQ(g.line_of_sight(a, b), sampled_clear) << "ray " << k;
    (sampled_clear ? clear : blocked)++;
  }
  EXPECT_GT(blocked, 50);
  EXPECT_GT(clear, 20);
}

TEST(GridTerrain, ValleyTargetIsSeenFromAboveWhenCondition22Holds) {
  // GIVEN a valley between two 6 m hills whose slopes stay under 45 deg = (pi - alpha)/2
  const GridTerrain g = sampled(101, 101, 1.0, [](double x, double) {
    return 6.0 * (std::exp(-0.5 * std::pow((x - 35.0) / 8.0, 2)) +
                  std::exp(-0.5 * std::pow((x - 65.0) / 8.0, 2)));
  });
  const CameraSpec camera;  // Z = 20 m, alpha = 90 deg
  ASSERT_LT(g.max_slope_angle(), (kPi - camera.fov) / 2.0);
  // THEN a target at the valley floor is seen from every point of its footprint
  const Vec2 valley(50.0, 50.0);
  const Vec3 target(valley.x(), valley.y(), g.height(valley));
  const double r = footprint_radius(camera, target.z());
  for (std::uint64_t k = 0; k < 500; ++k) {
    const double rho = r * std::sqrt(uniform(k, 20, 0.0, 1.0)), phi = uniform(k, 21, 0.0, 2.0 * kPi);
    const Vec2 uav = valley + rho * Vec2(std::cos(phi), std::sin(phi));
    const Sighting s = camera_sighting(camera, g, uav, target);
    ASSERT_TRUE(s.in_footprint);
    ASSERT_FALSE(s.occluded) << "hidden from " << uav.transpose();
  }
}

TEST(GridTerrain, NothingInsideAFootprintIsHiddenWhenCondition22Holds) {
  // The paper's claim for (22), checked on generated terrains: random targets on the surface,
  // random UAVs within their footprint, never occluded.
  const CameraSpec camera;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    TerrainSpec spec;
    spec.seed = seed;
    spec.hills = 10;
    spec.ridges = 2;
    spec.max_height = 4.0;
    spec.hill_radius = 15.0;
    const GridTerrain g = generate_procedural_terrain(spec, RegionSpec{});
    ASSERT_LT(g.max_slope_angle(), (kPi - camera.fov) / 2.0) << "seed " << seed;
    for (std::uint64_t k = 0; k < 400; ++k) {
      const Vec2 q(uniform(seed * 1000 + k, 30, 0.0, 100.0), uniform(seed * 1000 + k, 31, 0.0, 100.0));
      const Vec3 target(q.x(), q.y(), g.height(q));
      const double r = footprint_radius(camera, target.z());
      const double rho = r * std::sqrt(uniform(seed * 1000 + k, 32, 0.0, 1.0));
      const double phi = uniform(seed * 1000 + k, 33, 0.0, 2.0 * kPi);
      const Vec2 uav = q + rho * Vec2(std::cos(phi), std::sin(phi));
      ASSERT_FALSE(camera_sighting(camera, g, uav, target).occluded)
          << "seed " << seed << ", target " << q.transpose() << ", UAV " << uav.transpose();
    }
  }
}

TEST(GridTerrain, TargetBehindASteepHillIsHiddenWhenCondition22Fails) {
  // A 10 m hill with 60 deg flanks breaks (22); a target at its foot is hidden from a UAV on the
  // far side although inside the footprint.
  const GridTerrain g = sampled(101, 101, 1.0, [](double x, double) {
    return std::max(0.0, 10.0 - std::tan(kPi / 3.0) * std::abs(x - 50.0));
  });
  const CameraSpec camera;
  EXPECT_GT(g.max_slope_angle(), (kPi - camera.fov) / 2.0);
  const Vec3 target(56.0, 50.0, 0.0);
  const Sighting s = camera_sighting(camera, g, Vec2(42.0, 50.0), target);
  EXPECT_TRUE(s.in_footprint);
  EXPECT_TRUE(s.occluded);
}

TEST(ProceduralTerrain, SameSeedSameGridOtherSeedOtherGrid) {
  TerrainSpec spec;
  spec.seed = 7;
  spec.hills = 5;
  spec.ridges = 2;
  spec.max_height = 4.0;
  spec.resolution = 0.5;
  const RegionSpec region{100.0, 60.0};
  const GridTerrain a = generate_procedural_terrain(spec, region);
  const GridTerrain b = generate_procedural_terrain(spec, region);
  EXPECT_EQ(a.heights(), b.heights());
  EXPECT_EQ(a.columns(), 201);
  EXPECT_EQ(a.rows(), 121);
  EXPECT_EQ(a.max_height(), static_cast<double>(static_cast<float>(4.0)));
  spec.seed = 8;
  EXPECT_NE(generate_procedural_terrain(spec, region).heights(), a.heights());
  // No hills and no ridges: flat at 0.
  spec.hills = 0;
  spec.ridges = 0;
  EXPECT_EQ(generate_procedural_terrain(spec, region).max_height(), 0.0);
}

TEST(ProceduralTerrain, RefusesAGridTooLargeForTheTerrainTopic) {
  TerrainSpec spec;
  spec.resolution = 0.01;  // 10001 x 10001 nodes
  try {
    generate_procedural_terrain(spec, RegionSpec{});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("raise terrain.resolution"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uavcov
