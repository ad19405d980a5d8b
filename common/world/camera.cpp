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

}  // namespace uavcov
