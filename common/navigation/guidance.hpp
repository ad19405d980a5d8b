#pragma once
// The sliding-mode guidance law of section 4.2: F (9), g (10), u (11) and v (12).
#include "kinematics.hpp"
#include "types.hpp"

namespace uavcov {

// (9): the unit vector orthogonal to x1 (|x1| = 1) directed towards x2; zero when collinear.
Vec2 F(const Vec2& x1, const Vec2& x2);

// (10): +1 when (x1, x2) > 0, otherwise -1.
double g(const Vec2& x1, const Vec2& x2);

// (11)-(12) exactly as the paper writes them, with a = q_hat - p. When the target is behind
// ((h, a) <= 0) the speed is -Vmax and the turn steers -h towards a (Remark 1): the UAV backs
// towards the target instead of flying a circle.
ControlInput sliding_mode_law(const Vec2& heading, const Vec2& to_target, double vmax,
                              double umax);

// The law as applied over one sampling interval dt: the turn rate is the law's, except that the
// rotation stops on the sliding surface instead of overshooting it (the discrete-time
// equivalent control), which removes the +-Umax chattering of a sampled sliding mode.
ControlInput sliding_mode_step(const Vec2& heading, const Vec2& to_target, double vmax,
                               double umax, double dt);

}  // namespace uavcov
