#pragma once
// Small builders shared by the tests that need a Scenario: written in code, never loaded from
// YAML, so that these tests do not depend on the scenario loader.
#include "scenario.hpp"

namespace uavcov::test {

// A target that never moves: a polyline starting at `where`, nominal speed 0, no fluctuation.
inline TargetSpec stationary_target(TargetId id, const Vec2& where) {
  TargetSpec t;
  t.id = id;
  t.path.kind = PathKind::polyline;
  t.path.points = {where, where + Vec2(1.0, 0.0)};
  t.speed = 0.0;
  t.phase = 0.0;
  t.speed_variation = 0.0;
  return t;
}

inline UavSpec uav_at(UavId id, const Vec2& where, double heading = 0.0) {
  UavSpec u;
  u.id = id;
  u.position = where;
  u.heading = heading;
  return u;
}

// The paper's section-5 settings (100 m square, Z = 20 m, alpha = pi/2 so R = 20 m,
// Vmax = 1 m/s, Umax = 0.2, T = 10 s, delta = 0.1 s), flat, no UAVs or targets yet. The
// briefing is exact, so that hand-derived values do not carry a seeded error.
inline Scenario paper_scenario(Algorithm algorithm, double duration = 60.0) {
  Scenario s;
  s.name = "unit-test";
  s.duration = duration;
  s.dt = 0.1;
  s.seed = 1;
  s.algorithm = algorithm;
  s.estimation.initial = InitialBelief::exact;
  return s;
}

}  // namespace uavcov::test
