#pragma once
// The world's briefing of a scenario: what every UAV is told at the start.
#include "mission.hpp"
#include "scenario.hpp"

namespace uavcov {

// Priors are the true states at t = 0 (the paper's "known at its briefed position"): the nominal
// speed along the path, not the seeded fluctuation of the truth; off a fixed path, the first leg.
Mission make_mission(const Scenario& scenario);

}  // namespace uavcov
