#include "briefing.hpp"

#include "counter_rng.hpp"
#include "target_motion.hpp"

#include <algorithm>

namespace uavcov {

namespace {
// Streams of the briefing's measurement errors, apart from the camera's (world_sim.cpp).
constexpr std::uint64_t kBriefingPosition = 0x4252504FULL;  // "BRPO"
constexpr std::uint64_t kBriefingVelocity = 0x42525645ULL;  // "BRVE"
}  // namespace

Mission make_mission(const Scenario& scenario) {
  Mission mission;
  mission.scenario = scenario;
  const EstimationSpec& e = scenario.estimation;
  for (const TargetSpec& t : scenario.targets) {
    const TargetMotion motion(t, scenario);
    TargetPrior prior{t.id, motion.position(0.0), Vec2::Zero()};
    if (e.initial == InitialBelief::measured) {
      const auto id = static_cast<std::uint64_t>(t.id);
      prior.position += uniform_in_disc(scenario.seed, {kBriefingPosition, id}, e.position_error);
      prior.velocity = motion.velocity(0.0) +
                       uniform_in_disc(scenario.seed, {kBriefingVelocity, id}, e.speed_error);
    } else if (motion.kind() == MotionKind::random_walk) {
      prior.velocity = motion.velocity(0.0);
    } else {
      const double s0 = motion.arc(0.0);
      if (motion.path().moving(s0)) prior.velocity = t.speed * motion.path().direction(s0);
    }
    mission.priors.push_back(prior);
  }
  std::sort(mission.priors.begin(), mission.priors.end(),
            [](const TargetPrior& a, const TargetPrior& b) { return a.target < b.target; });
  return mission;
}

}  // namespace uavcov
