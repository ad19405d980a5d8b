#pragma once
// The ground under the region: heights, line of sight, and the two numbers the paper's
// conditions (21) and (22) need.
#include "types.hpp"

namespace uavcov {

class Terrain {
 public:
  virtual ~Terrain() = default;
  // Ground height at a horizontal position, m.
  virtual double height(const Vec2& xy) const = 0;
  // True when the segment from `from` to `to` nowhere passes below the ground surface.
  virtual bool line_of_sight(const Vec3& from, const Vec3& to) const = 0;
  // Z_max of (21), m.
  virtual double max_height() const = 0;
  // alpha_0 of (22): the steepest slope angle of the ground, rad.
  virtual double max_slope_angle() const = 0;
};

class FlatTerrain final : public Terrain {
 public:
  double height(const Vec2&) const override { return 0.0; }
  bool line_of_sight(const Vec3&, const Vec3&) const override { return true; }
  double max_height() const override { return 0.0; }
  double max_slope_angle() const override { return 0.0; }
};

}  // namespace uavcov
