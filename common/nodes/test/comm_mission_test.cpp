// Missions over the link model (scenario comm:), in process: what the links table measures, and
// what the model changes and does not.
#include "mission_runner.hpp"
#include "scenario_loader.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace uavcov {
namespace {

Scenario shipped(const std::string& name, const std::vector<std::string>& overrides) {
  return load_scenario_file(std::string(UAVCOV_SCENARIO_DIR) + "/" + name + ".yaml", overrides);
}

MissionReport run(const Scenario& s) { return run_in_process(s, std::make_shared<FlatTerrain>()); }

std::size_t directed_links(const Scenario& s) { return s.uavs.size() * (s.uavs.size() - 1); }

TEST(CommMission, PerfectLinksAreMeasuredAsPerfect) {
  const Scenario s = shipped("team4", {"duration=100"});
  const MissionReport r = run(s);
  ASSERT_EQ(r.links.size(), directed_links(s));
  for (const LinkReport& l : r.links) {
    EXPECT_NE(l.from, l.to);
    EXPECT_EQ(l.received, l.sent) << l.from << " -> " << l.to;
    EXPECT_EQ(l.delivery_ratio, 1.0);
    EXPECT_EQ(l.longest_outage, 0.0);
    EXPECT_EQ(l.median_age, 0.0);
    // Up to the last snapshot the monitor had (t = 99 s or 100 s), one state a tick.
    EXPECT_GE(l.sent, 990);
  }
}

TEST(CommMission, ACommSectionWithoutLossFliesAsThePerfectLinks) {
  const MissionReport perfect = run(shipped("fig9", {}));
  const MissionReport modelled = run(shipped("fig9", {"comm.loss=0", "comm.max_age=0.5"}));
  EXPECT_EQ(perfect.visits, modelled.visits);
  EXPECT_EQ(perfect.max_revisit, modelled.max_revisit);
}

TEST(CommMission, ThirtyPercentLossIsMeasuredAsSeventyPercentDelivered) {
  const Scenario s = shipped("team4", {"comm.loss=0.3"});
  const MissionReport r = run(s);
  ASSERT_EQ(r.links.size(), directed_links(s));
  for (const LinkReport& l : r.links) {
    // About 5000 states a link: the standard error of the ratio is 0.0065.
    EXPECT_NEAR(l.delivery_ratio, 0.7, 0.03) << l.from << " -> " << l.to;
    EXPECT_GT(l.longest_outage, 0.2);  // three losses in a row happen in 5000 ticks
    EXPECT_EQ(l.median_age, 0.0);      // most ticks have this tick's state
  }
  EXPECT_NE(r.visits, run(shipped("team4", {})).visits);  // and the team flies otherwise
}

TEST(CommMission, LatencyShowsAsTheAgeOfTheNewestState) {
  const MissionReport r = run(shipped("fig9", {"duration=100", "comm.latency.fixed_ticks=3"}));
  ASSERT_EQ(r.links.size(), 2u);
  for (const LinkReport& l : r.links) {
    EXPECT_EQ(l.delivery_ratio, 1.0);
    EXPECT_DOUBLE_EQ(l.median_age, 0.3);
  }
}

TEST(CommMission, BurstsAreLongerOutagesThanIndependentLossOfTheSameRate) {
  const MissionReport independent = run(shipped("fig9", {"comm.loss=0.3"}));
  const MissionReport bursty =
      run(shipped("fig9", {"comm.burst.mean_length=20", "comm.burst.bad_fraction=0.3"}));
  ASSERT_EQ(bursty.links.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(bursty.links[i].delivery_ratio, 0.7, 0.1);
    EXPECT_GT(bursty.links[i].longest_outage, 2.0 * independent.links[i].longest_outage);
  }
}

TEST(CommMission, BeyondRadioRangeNothingIsDelivered) {
  // Figure 9's UAVs start 85 m apart and keep to their own halves: within 5 m they hear (almost)
  // nothing of the 500 states, within 200 m everything.
  const auto received = [](const MissionReport& r) {
    std::int64_t n = 0;
    for (const LinkReport& l : r.links) n += l.received;
    return n;
  };
  EXPECT_LT(received(run(shipped("fig9", {"duration=50", "comm.range.kind=disk",
                                          "comm.range.radius=5"}))),
            50);
  EXPECT_GE(received(run(shipped("fig9", {"duration=50", "comm.range.kind=disk",
                                          "comm.range.radius=200"}))),
            2 * 490);
}

}  // namespace
}  // namespace uavcov
