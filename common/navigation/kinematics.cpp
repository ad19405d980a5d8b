#include "kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov {

ControlInput constrain(const ControlInput& command, const Vec2& heading, double vmax,
                       double umax) {
  ControlInput out;
  out.speed = std::clamp(command.speed, -vmax, vmax);
  // Removing the component along h enforces (4); then the norm bound of (3).
  Vec2 turn = command.turn - command.turn.dot(heading) * heading;
  const double norm = turn.norm();
  if (norm > umax) turn *= umax / norm;
  out.turn = turn;
  return out;
}

double signed_turn_rate(const Vec2& heading, const Vec2& turn) {
  return perpendicular(heading).dot(turn);
}

UnicycleState integrate(const UnicycleState& state, const ControlInput& control, double dt) {
  const Vec2& h = state.heading;
  const Vec2 h_perp = perpendicular(h);
  const double rate = signed_turn_rate(h, control.turn);
  const double angle = rate * dt;
  // Along-heading and sideways displacement of the arc, per unit speed:
  // integral of R(rate s) h ds = (sin(a)/rate) h + ((1 - cos(a))/rate) perp(h).
  double along = dt;
  double side = 0.0;
  if (std::abs(angle) > 1e-6) {
    along = std::sin(angle) / rate;
    side = (1.0 - std::cos(angle)) / rate;
  } else {
    // Series of the same expressions: exact to rounding for tiny angles, no 0/0.
    along = dt * (1.0 - angle * angle / 6.0);
    side = dt * (angle / 2.0 - angle * angle * angle / 24.0);
  }
  UnicycleState next;
  next.position = state.position + control.speed * (along * h + side * h_perp);
  Vec2 heading = std::cos(angle) * h + std::sin(angle) * h_perp;
  next.heading = heading / heading.norm();
  return next;
}

}  // namespace uavcov
