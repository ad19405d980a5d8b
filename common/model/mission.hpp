#pragma once
// The mission briefing the world gives every UAV: the scenario (limits, camera, roster,
// algorithm, uncertainty) and each target's prior, its position and velocity at t = 0. The world
// makes it (world/briefing.hpp).
#include "messages.hpp"
#include "scenario.hpp"

#include <vector>

namespace uavcov {

struct TargetPrior {
  TargetId target = 0;
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
};

struct Mission {
  Scenario scenario;  // target paths inside are usable only when estimation.paths_known
  std::vector<TargetPrior> priors;  // sorted by target id
};

}  // namespace uavcov
