#pragma once
// What a ground-facing camera sees: the footprint (5), generalised to ground height z as
// (Z - z) tan(alpha / 2), and occlusion by the terrain along the line of sight.
#include "scenario.hpp"
#include "terrain.hpp"

namespace uavcov {

// (5) for a target at ground height z: R = (Z - z) tan(alpha / 2).
double footprint_radius(const CameraSpec& camera, double ground_height = 0.0);

struct Sighting {
  bool in_footprint = false;
  bool occluded = false;  // inside the footprint but the terrain blocks the line of sight
  bool seen() const { return in_footprint && !occluded; }
};

// Whether a UAV at horizontal position uav_xy (altitude camera.altitude) sees a target at
// `target` (x, y, z on the ground).
Sighting camera_sighting(const CameraSpec& camera, const Terrain& terrain, const Vec2& uav_xy,
                         const Vec3& target);

}  // namespace uavcov
