#include "briefing.hpp"

#include "target_motion.hpp"

#include <algorithm>

namespace uavcov {

Mission make_mission(const Scenario& scenario) {
  Mission mission;
  mission.scenario = scenario;
  for (const TargetSpec& t : scenario.targets) {
    const TargetMotion motion(t, scenario);
    const double s0 = motion.arc(0.0);
    Vec2 velocity = Vec2::Zero();
    if (motion.kind() == MotionKind::random_walk) {
      velocity = motion.velocity(0.0);
    } else if (motion.path().moving(s0)) {
      velocity = t.speed * motion.path().direction(s0);
    }
    mission.priors.push_back({t.id, motion.position(0.0), velocity});
  }
  std::sort(mission.priors.begin(), mission.priors.end(),
            [](const TargetPrior& a, const TargetPrior& b) { return a.target < b.target; });
  return mission;
}

}  // namespace uavcov
