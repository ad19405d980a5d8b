#pragma once
// The world's briefing of a scenario: what every UAV is told at the start.
#include "mission.hpp"
#include "scenario.hpp"

namespace uavcov {

// Priors: with estimation.initial = measured (the default), each target's true position and
// velocity at t = 0 measured as the camera measures them, the errors uniform in discs of radius
// position_error and epsilon, seeded by the mission seed and the target id (so every UAV, and the
// in-process runner, is told the same). With exact, the true position and the nominal velocity
// along the path (not the seeded fluctuation of the truth); off a fixed path, the first leg's.
Mission make_mission(const Scenario& scenario);

}  // namespace uavcov
