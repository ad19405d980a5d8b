#pragma once
// What a ground-facing camera sees: the footprint (5), generalised to ground height z as
// (Z - z) tan(alpha / 2), and occlusion by the terrain along the line of sight.
#include "scenario.hpp"
#include "terrain.hpp"

namespace uavcov {

// (5) for a target at ground height z: R = (Z - z) tan(alpha / 2).
double footprint_radius(const CameraSpec& camera, double ground_height = 0.0);

// (5) with tan(alpha / 2) computed once, for the coverage count that asks it of every target
// every tick. radius(z) equals footprint_radius(camera, z) bit for bit.
class Footprint {
 public:
  explicit Footprint(const CameraSpec& camera);
  double radius(double ground_height) const { return (altitude_ - ground_height) * tan_half_fov_; }

 private:
  double altitude_;
  double tan_half_fov_;
};

struct Sighting {
  bool in_footprint = false;
  bool occluded = false;  // inside the footprint but the terrain blocks the line of sight
  bool seen() const { return in_footprint && !occluded; }
};

// Whether a UAV at horizontal position uav_xy (altitude camera.altitude) sees a target at
// `target` (x, y, z on the ground).
Sighting camera_sighting(const CameraSpec& camera, const Terrain& terrain, const Vec2& uav_xy,
                         const Vec3& target);
// The same with the target's footprint radius already known (footprint_radius(camera,
// target.z())), for loops over every UAV-target pair: inline, since it runs for each of them
// every tick and mostly ends at the distance test.
inline Sighting camera_sighting(const CameraSpec& camera, const Terrain& terrain,
                                const Vec2& uav_xy, const Vec3& target, double radius) {
  Sighting sighting;
  // Compared squared: no square root per pair.
  sighting.in_footprint = radius > 0.0 && (target.head<2>() - uav_xy).squaredNorm() <= radius * radius;
  if (sighting.in_footprint) {
    sighting.occluded = !terrain.line_of_sight(Vec3(uav_xy.x(), uav_xy.y(), camera.altitude), target);
  }
  return sighting;
}

}  // namespace uavcov
