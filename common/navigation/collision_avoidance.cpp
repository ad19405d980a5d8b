#include "collision_avoidance.hpp"

#include <limits>

namespace uavcov {

YieldDecision collision_rule(UavId self, const Vec2& position, const std::vector<UavView>& team,
                             double d_safe) {
  YieldDecision decision;
  double nearest = std::numeric_limits<double>::infinity();
  Vec2 away = Vec2::Zero();
  for (const UavView& other : team) {
    if (other.id >= self) continue;
    const Vec2 offset = position - other.position;
    const double d = offset.norm();
    if (d >= d_safe) continue;
    decision.yield = true;
    if (d < nearest) {
      nearest = d;
      decision.to = other.id;
    }
    // Nearer teammates push harder; two UAVs on the same spot separate along +x.
    away += d > 0.0 ? Vec2(offset / (d * d)) : Vec2(1.0, 0.0);
  }
  if (decision.yield) {
    decision.away = away.norm() > 0.0 ? Vec2(away.normalized()) : Vec2(1.0, 0.0);
  }
  return decision;
}

}  // namespace uavcov

namespace uavcov {

double keep_apart_trigger(double d_safe, double vmax, double dt) {
  return d_safe + 2.25 * vmax * dt;
}

double keep_apart_yield_distance(double d_safe, double vmax, double umax, double dt) {
  return keep_apart_trigger(d_safe, vmax, dt) + vmax * (0.5 * kPi - 1.0) / umax;
}

bool closes_in(UavId self, const Vec2& from, const Vec2& to, const std::vector<UavView>& team,
               double within) {
  const Vec2 step = to - from;
  for (const UavView& other : team) {
    if (other.id == self) continue;
    const Vec2 offset = from - other.position;
    if (offset.norm() < within && step.dot(offset) < 0.0) return true;
  }
  return false;
}

}  // namespace uavcov
