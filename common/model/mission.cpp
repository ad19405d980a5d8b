#include "mission.hpp"

namespace uavcov {

Mission as_briefed(const Mission& mission, const std::string& mission_id) {
  Mission out = mission;
  Scenario& s = out.scenario;
  const Scenario defaults;
  s.source_path = "mission " + mission_id;
  const TerrainSpec terrain = s.terrain;
  s.terrain = defaults.terrain;
  s.terrain.kind = terrain.kind;
  s.terrain.z_safe = terrain.z_safe;
  s.terrain.max_height = terrain.max_height;
  s.roads = defaults.roads;
  // How the briefing was drawn stays with the world: the priors carry what the team was told.
  s.estimation.initial = defaults.estimation.initial;
  for (TargetSpec& t : s.targets) {
    t.motion = TargetSpec{}.motion;
    if (!s.estimation.paths_known) {
      t.path = PathSpec{};
      t.phase = 0.0;
    }
  }
  return out;
}

}  // namespace uavcov
