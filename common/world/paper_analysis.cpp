#include "paper_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace uavcov {

double farthest_path_length(const RegionSpec& region) {
  return std::hypot(region.width, region.height);
}

double max_revisit_for_condition_8(double footprint_radius, double speed_error) {
  if (speed_error <= 0.0) return std::numeric_limits<double>::infinity();
  return footprint_radius / speed_error;
}

double max_targets_one_uav(double footprint_radius, double vmax, double speed_error, double L) {
  if (speed_error <= 0.0 || L <= 0.0) return std::numeric_limits<double>::infinity();
  return footprint_radius * vmax / (speed_error * L);
}

std::optional<double> min_team_size(int targets, double footprint_radius, double vmax,
                                    double speed_error, double L) {
  const double denominator = footprint_radius * vmax - speed_error * L;
  if (denominator <= 0.0) return std::nullopt;
  return static_cast<double>(targets) * speed_error * L / denominator;
}

TerrainConditions terrain_conditions(const Scenario& scenario, const Terrain& terrain) {
  TerrainConditions c;
  c.z_max = terrain.max_height();
  c.condition_21 = scenario.camera.altitude >= c.z_max + scenario.terrain.z_safe;
  c.alpha0 = terrain.max_slope_angle();
  c.alpha0_limit = (kPi - scenario.camera.fov) / 2.0;
  c.condition_22 = c.alpha0 < c.alpha0_limit;
  return c;
}

void require_condition_21(const Scenario& scenario, const Terrain& terrain) {
  const TerrainConditions c = terrain_conditions(scenario, terrain);
  if (c.condition_21) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "refusing to fly: camera altitude Z = %.2f m is below Z_max + Z_safe = %.2f + %.2f "
                "= %.2f m (condition (21)); raise camera.altitude or lower terrain.z_safe",
                scenario.camera.altitude, c.z_max, scenario.terrain.z_safe,
                c.z_max + scenario.terrain.z_safe);
  throw std::runtime_error((scenario.source_path.empty() ? scenario.name : scenario.source_path) +
                           ": " + text);
}

}  // namespace uavcov
