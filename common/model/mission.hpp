#pragma once
// The mission briefing the world gives every UAV: the scenario (limits, camera, roster,
// algorithm, uncertainty) and each target's prior, its position and velocity at t = 0. The world
// makes it (world/briefing.hpp).
#include "messages.hpp"
#include "scenario.hpp"

#include <string>
#include <vector>

namespace uavcov {

struct TargetPrior {
  TargetId target = 0;
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();

  bool operator==(const TargetPrior&) const = default;
};

struct Mission {
  Scenario scenario;  // target paths inside are usable only when estimation.paths_known
  std::vector<TargetPrior> priors;  // sorted by target id

  bool operator==(const Mission&) const = default;
};

// The mission as the briefing carries it to the team, whichever bus carries it: what a UAV may
// know and what the monitor needs, nothing the world keeps to itself. Deliberately not sent:
// where the scenario was loaded from (source_path becomes "mission <id>"), how the terrain was
// made (seed, hills, ridges, resolution, file, scale, offset: its heights travel on the terrain
// topic), how targets off a fixed path move (motion, roads), and, with unknown paths, the paths
// and phases themselves.
Mission as_briefed(const Mission& mission, const std::string& mission_id);

}  // namespace uavcov
