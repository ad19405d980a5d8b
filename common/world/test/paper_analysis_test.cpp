// The paper's analysis: (5), L, (8), (17), (19), (21), (22).
#include "paper_analysis.hpp"

#include "camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace uavcov {
namespace {

// The section-5 numbers: Z = 20 m, alpha = pi/2, epsilon = 0.1 m/s, Vmax = 1 m/s, 100 m square.
constexpr double kR = 20.0;
constexpr double kEps = 0.1;
constexpr double kVmax = 1.0;

TEST(PaperAnalysis, FootprintRadiusIsZTanHalfAlpha) {
  // (5): R = 20 tan(pi/4) = 20.
  CameraSpec camera;
  camera.altitude = 20.0;
  camera.fov = kPi / 2.0;
  EXPECT_NEAR(footprint_radius(camera), 20.0, 1e-12);
  // A target on ground 8 m high sees a footprint of (20 - 8) tan(pi/4) = 12.
  EXPECT_NEAR(footprint_radius(camera, 8.0), 12.0, 1e-12);
  // alpha = 2 atan(0.5): R = 10.
  camera.fov = 2.0 * std::atan(0.5);
  EXPECT_NEAR(footprint_radius(camera), 10.0, 1e-12);
}

TEST(PaperAnalysis, LongestPathIsTheDiagonal) {
  // L = sqrt(100^2 + 100^2) = 100 sqrt 2 = 141.4213562.
  EXPECT_NEAR(farthest_path_length({100.0, 100.0}), 100.0 * std::sqrt(2.0), 1e-12);
  // 30 x 40: 50.
  EXPECT_NEAR(farthest_path_length({30.0, 40.0}), 50.0, 1e-12);
}

TEST(PaperAnalysis, Condition8) {
  // epsilon tau <= R: tau <= 20 / 0.1 = 200 s.
  EXPECT_NEAR(max_revisit_for_condition_8(kR, kEps), 200.0, 1e-12);
  EXPECT_EQ(max_revisit_for_condition_8(kR, 0.0), std::numeric_limits<double>::infinity());
}

TEST(PaperAnalysis, Bound17OnTargetsForOneUav) {
  // M <= R Vmax / (epsilon L) = 20 * 1 / (0.1 * 141.42136) = 1.4142136 (= sqrt 2).
  const double L = 100.0 * std::sqrt(2.0);
  EXPECT_NEAR(max_targets_one_uav(kR, kVmax, kEps, L), 1.41421356237, 1e-10);
  // Doubling Vmax doubles the bound.
  EXPECT_NEAR(max_targets_one_uav(kR, 2.0, kEps, L), 2.82842712475, 1e-10);
  EXPECT_EQ(max_targets_one_uav(kR, kVmax, 0.0, L), std::numeric_limits<double>::infinity());
}

TEST(PaperAnalysis, Bound19OnTheTeamSize) {
  // N >= M epsilon L / (R Vmax - epsilon L) = 5 * 14.142136 / (20 - 14.142136)
  //   = 70.710678 / 5.857864 = 12.0710678 (= 5 (sqrt 2 + 1)).
  const double L = 100.0 * std::sqrt(2.0);
  const std::optional<double> n = min_team_size(5, kR, kVmax, kEps, L);
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(*n, 12.0710678119, 1e-9);
  // One target: 14.142136 / 5.857864 = 2.4142136.
  EXPECT_NEAR(*min_team_size(1, kR, kVmax, kEps, L), 2.41421356237, 1e-10);
}

TEST(PaperAnalysis, Bound19IsEmptyWhenRVmaxDoesNotExceedEpsilonL) {
  // R Vmax = 10 * 1 = 10 = epsilon L = 0.1 * 100: no team size satisfies (18) with (8).
  EXPECT_FALSE(min_team_size(5, 10.0, 1.0, 0.1, 100.0).has_value());
  // R Vmax = 5 < 10.
  EXPECT_FALSE(min_team_size(5, 5.0, 1.0, 0.1, 100.0).has_value());
  // Just above: 10.5 - 10 = 0.5, N >= 5 * 10 / 0.5 = 100.
  EXPECT_NEAR(*min_team_size(5, 10.5, 1.0, 0.1, 100.0), 100.0, 1e-9);
}

// A terrain with given Z_max and steepest slope, for the conditions only.
class FixedTerrain final : public Terrain {
 public:
  FixedTerrain(double z_max, double slope) : z_max_(z_max), slope_(slope) {}
  double height(const Vec2&) const override { return 0.0; }
  bool line_of_sight(const Vec3&, const Vec3&) const override { return true; }
  double max_height() const override { return z_max_; }
  double max_slope_angle() const override { return slope_; }

 private:
  double z_max_;
  double slope_;
};

TEST(PaperAnalysis, TerrainConditionsOnFlatGround) {
  // Flat: Z_max = 0, (21) 20 >= 0 + 5; alpha0 = 0 < (pi - pi/2)/2 = pi/4, (22).
  Scenario s;
  s.camera.altitude = 20.0;
  s.camera.fov = kPi / 2.0;
  s.terrain.z_safe = 5.0;
  const TerrainConditions c = terrain_conditions(s, FlatTerrain());
  EXPECT_EQ(c.z_max, 0.0);
  EXPECT_TRUE(c.condition_21);
  EXPECT_EQ(c.alpha0, 0.0);
  EXPECT_NEAR(c.alpha0_limit, kPi / 4.0, 1e-15);
  EXPECT_TRUE(c.condition_22);
  // Flying at 4 m with Z_safe 5 breaks (21) even on flat ground.
  s.camera.altitude = 4.0;
  EXPECT_FALSE(terrain_conditions(s, FlatTerrain()).condition_21);
}

TEST(PaperAnalysis, TerrainConditionsAtTheirBoundaries) {
  Scenario s;
  s.camera.altitude = 20.0;
  s.camera.fov = kPi / 2.0;
  s.terrain.z_safe = 5.0;
  // (21) is "Z >= Z_max + Z_safe": 15 + 5 = 20 holds, 15.5 + 5 does not.
  EXPECT_TRUE(terrain_conditions(s, FixedTerrain(15.0, 0.0)).condition_21);
  EXPECT_FALSE(terrain_conditions(s, FixedTerrain(15.5, 0.0)).condition_21);
  // (22) is strict: alpha0 = pi/4 fails, a little less holds; a wider camera (alpha = 2pi/3)
  // lowers the limit to pi/6 = 0.5236, so a 0.6 rad slope then fails.
  EXPECT_FALSE(terrain_conditions(s, FixedTerrain(0.0, kPi / 4.0)).condition_22);
  EXPECT_TRUE(terrain_conditions(s, FixedTerrain(0.0, kPi / 4.0 - 1e-6)).condition_22);
  EXPECT_TRUE(terrain_conditions(s, FixedTerrain(0.0, 0.6)).condition_22);
  s.camera.fov = 2.0 * kPi / 3.0;
  EXPECT_FALSE(terrain_conditions(s, FixedTerrain(0.0, 0.6)).condition_22);
}

}  // namespace
}  // namespace uavcov
