#pragma once
// The paper's analysis: condition (8), the bound (17) on the targets one UAV can survey, the bound
// (19) on the team size, and the terrain conditions (21) and (22).
#include "scenario.hpp"
#include "terrain.hpp"

#include <optional>

namespace uavcov {

// L of section 4.2: the shortest path joining the two farthest points of Q whose curvature is at
// most Umax / Vmax. For the rectangular region that is its diagonal (a straight line).
double farthest_path_length(const RegionSpec& region);

// (8): epsilon tau <= R. Returns the largest tau the condition allows (R / epsilon; infinite for
// epsilon = 0).
double max_revisit_for_condition_8(double footprint_radius, double speed_error);

// (17): M <= R Vmax / (epsilon L).
double max_targets_one_uav(double footprint_radius, double vmax, double speed_error, double L);

// (19): N >= M epsilon L / (R Vmax - epsilon L); empty when R Vmax <= epsilon L (no team size
// satisfies (18) with (8)).
std::optional<double> min_team_size(int targets, double footprint_radius, double vmax,
                                    double speed_error, double L);

struct TerrainConditions {
  double z_max = 0.0;            // highest ground, m
  bool condition_21 = true;      // Z >= Z_max + Z_safe
  double alpha0 = 0.0;           // steepest slope, rad
  double alpha0_limit = 0.0;     // (pi - alpha) / 2, rad
  bool condition_22 = true;      // alpha0 < (pi - alpha) / 2
};
TerrainConditions terrain_conditions(const Scenario& scenario, const Terrain& terrain);

// (21) is a safety rule, not a performance bound: nothing flies below Z_max + Z_safe.
// @throws std::runtime_error with Z, Z_max and Z_safe when Z < Z_max + Z_safe.
void require_condition_21(const Scenario& scenario, const Terrain& terrain);

}  // namespace uavcov
