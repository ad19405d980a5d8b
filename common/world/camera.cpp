#include "camera.hpp"

#include <cmath>

namespace uavcov {

Footprint::Footprint(const CameraSpec& camera)
    : altitude_(camera.altitude), tan_half_fov_(std::tan(camera.fov / 2.0)) {}

double footprint_radius(const CameraSpec& camera, double ground_height) {
  return Footprint(camera).radius(ground_height);
}

Sighting camera_sighting(const CameraSpec& camera, const Terrain& terrain, const Vec2& uav_xy,
                         const Vec3& target) {
  return camera_sighting(camera, terrain, uav_xy, target, footprint_radius(camera, target.z()));
}

Sighting camera_sighting(const CameraSpec& camera, const Terrain& terrain, const Vec2& uav_xy,
                         const Vec3& target, double radius) {
  Sighting sighting;
  const Vec2 target_xy = target.head<2>();
  // Compared squared: the footprint test runs for every UAV-target pair every tick.
  sighting.in_footprint = radius > 0.0 && (target_xy - uav_xy).squaredNorm() <= radius * radius;
  if (sighting.in_footprint) {
    const Vec3 eye(uav_xy.x(), uav_xy.y(), camera.altitude);
    sighting.occluded = !terrain.line_of_sight(eye, target);
  }
  return sighting;
}

}  // namespace uavcov
