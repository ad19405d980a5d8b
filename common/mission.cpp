#include "mission.hpp"

#include "target_motion.hpp"

#include <algorithm>

namespace uavcov {

Mission make_mission(const Scenario& scenario) {
  Mission mission;
  mission.scenario = scenario;
  for (const TargetSpec& t : scenario.targets) {
    const TargetMotion motion(t, scenario.seed);
    // The briefing knows the nominal speed, not the seeded fluctuation of the truth.
    const double s0 = motion.arc(0.0);
    const Vec2 velocity = motion.path().moving(s0)
                              ? Vec2(t.speed * motion.path().direction(s0))
                              : Vec2(Vec2::Zero());
    mission.priors.push_back({t.id, motion.position(0.0), velocity});
  }
  std::sort(mission.priors.begin(), mission.priors.end(),
            [](const TargetPrior& a, const TargetPrior& b) { return a.target < b.target; });
  return mission;
}

}  // namespace uavcov
