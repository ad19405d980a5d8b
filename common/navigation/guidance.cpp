#include "guidance.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov {

Vec2 F(const Vec2& x1, const Vec2& x2) {
  const Vec2 f = x2 - x1.dot(x2) * x1;
  const double norm = f.norm();
  // Collinear within rounding counts as collinear: f is then only noise in its direction.
  if (norm <= 1e-12 * x2.norm() || norm == 0.0) return Vec2::Zero();
  return f / norm;
}

double g(const Vec2& x1, const Vec2& x2) { return x1.dot(x2) > 0.0 ? 1.0 : -1.0; }

ControlInput sliding_mode_law(const Vec2& heading, const Vec2& to_target, double vmax,
                              double umax) {
  const double sign = g(heading, to_target);
  return {vmax * sign, umax * sign * F(heading, to_target)};
}

ControlInput sliding_mode_step(const Vec2& heading, const Vec2& to_target, double vmax,
                               double umax, double dt) {
  ControlInput law = sliding_mode_law(heading, to_target, vmax, umax);
  const double distance = to_target.norm();
  if (distance == 0.0 || dt <= 0.0) return law;
  // Angle between the direction of travel (sign * h) and a: what the turn must remove.
  const Vec2 travel = (law.speed >= 0.0 ? 1.0 : -1.0) * heading;
  // atan2 of (cross, dot), not acos of the cosine: acos cannot resolve angles below ~1e-8 rad
  // (cos rounds to 1), which let the heading drift off the line of sight and then overshoot it.
  const double remaining = std::atan2(std::abs(cross(travel, to_target)), travel.dot(to_target));
  const double rate = std::min(umax, remaining / dt);
  const double norm = law.turn.norm();
  if (norm > 0.0) law.turn *= rate / norm;
  return law;
}

}  // namespace uavcov
