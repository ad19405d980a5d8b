#pragma once
// The UAV model (1)-(4): p' = v h, h' = u, |u| <= Umax, v in [-Vmax, Vmax], (h, u) = 0.
#include "types.hpp"

namespace uavcov {

struct UnicycleState {
  Vec2 position = Vec2::Zero();  // p, m
  Vec2 heading{1.0, 0.0};        // h, unit vector
};

struct ControlInput {
  double speed = 0.0;      // v, m/s
  Vec2 turn = Vec2::Zero();  // u, orthogonal to h; |u| is the turn rate in rad/s
};

// Brings a command inside (3)-(4): v clipped to [-vmax, vmax]; u projected orthogonal to h
// and its norm clipped to umax.
ControlInput constrain(const ControlInput& command, const Vec2& heading, double vmax,
                       double umax);

// Signed turn rate of u about +z (counter-clockwise positive); u = rate * perp(h).
double signed_turn_rate(const Vec2& heading, const Vec2& turn);

// Exact solution of (1)-(2) over dt for a control held constant in the body frame (constant
// speed and turn rate): the heading rotates by rate * dt and the position follows the arc.
// The heading is renormalised so that |h| = 1 holds to rounding over any number of steps.
UnicycleState integrate(const UnicycleState& state, const ControlInput& control, double dt);

inline Vec2 perpendicular(const Vec2& v) { return {-v.y(), v.x()}; }

}  // namespace uavcov
