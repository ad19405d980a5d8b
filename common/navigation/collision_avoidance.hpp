#pragma once
// Keeping UAVs apart. The paper's collision rule (section 4.3): when two UAVs are closer than
// d_safe, the one with the smaller id carries on and the other yields (holds, or backs away)
// until they are d_safe apart again; so a pair can come closer than d_safe. Ours
// (`avoidance: keep_apart`): the larger id backs away from keep_apart_yield_distance() on,
// early enough that the other rarely has to wait, and from keep_apart_trigger() on neither UAV
// of a pair steps closer to the other; no pair comes closer than d_safe.
#include "pursuit_selection.hpp"
#include "types.hpp"

#include <vector>

namespace uavcov {

struct YieldDecision {
  bool yield = false;
  UavId to = 0;                 // the nearest teammate with a smaller id inside d_safe
  Vec2 away = Vec2::Zero();     // unit direction away from the teammates yielded to
};

// `team` holds the live teammates (the UAV itself may be in it; it is skipped).
YieldDecision collision_rule(UavId self, const Vec2& position, const std::vector<UavView>& team,
                             double d_safe);

// The distance from which keep_apart acts. Two UAVs at most Vmax fast close in by at most
// 2 Vmax dt in a tick, so a pair that stops closing in from d_safe + 2 Vmax dt on never gets
// nearer than d_safe; a quarter step more absorbs the rounding of the arcs.
double keep_apart_trigger(double d_safe, double vmax, double dt);

// Where keep_apart's larger id starts to back away: a UAV backing away flies along its heading,
// at Vmax cos(phi) away from the other when its heading is phi off the line, and turns phi
// away at Umax; the other, flying straight at it at Vmax, gains at most
// Vmax (pi/2 - 1) / Umax meanwhile (phi = pi/2). Starting that much beyond keep_apart_trigger,
// a single pair does not reach it.
double keep_apart_yield_distance(double d_safe, double vmax, double umax, double dt);

// Whether a step from `from` to `to` moves towards a teammate nearer than `within` (the
// displacement has a component towards it). When neither UAV of a pair does, their distance
// does not shrink: with u the unit vector from j to i, |p_i' - p_j'| >= (p_i' - p_j') . u =
// d + (p_i' - p_i) . u - (p_j' - p_j) . u >= d.
bool closes_in(UavId self, const Vec2& from, const Vec2& to, const std::vector<UavView>& team,
               double within);

}  // namespace uavcov
