// Losses and searches counted from the UAV states the bus carries.
#include "loss_statistics.hpp"

#include <gtest/gtest.h>

namespace uavcov {
namespace {

UavState state(UavId uav, double time, UavMode mode, TargetId pursuit,
               std::vector<Observation> observed = {}) {
  UavState s;
  s.uav = uav;
  s.time = time;
  s.mode = mode;
  s.pursuit = pursuit;
  s.observed = std::move(observed);
  return s;
}

Observation seen(TargetId target, double time) { return {target, time, Vec2::Zero(), Vec2::Zero()}; }

TEST(LossTracker, ALossRunsFromTheFirstSearchingStateToTheNextSighting) {
  // UAV 1 searches for target 3 from t = 10; UAV 2 sees it at t = 14 (reported at 14.1).
  // Target 4 is lost by UAV 2 at t = 20 and never found: it counts until the end, 30 s.
  LossTracker t(0.1);
  t.record({state(1, 9.9, UavMode::pursuing, 3), state(2, 9.9, UavMode::pursuing, 4)});
  t.record({state(1, 10.0, UavMode::searching, 3), state(2, 10.0, UavMode::pursuing, 4)});
  t.record({state(1, 10.1, UavMode::searching, 3), state(2, 10.1, UavMode::pursuing, 4)});
  t.record({state(1, 14.1, UavMode::searching, 3), state(2, 14.1, UavMode::pursuing, 4, {seen(3, 14.0)})});
  t.record({state(1, 20.0, UavMode::pursuing, 5), state(2, 20.0, UavMode::searching, 4)});
  t.finish(30.0);
  ASSERT_EQ(t.losses().size(), 2u);
  const TargetLoss& a = t.losses()[0];
  EXPECT_EQ(a.target, 3);
  EXPECT_EQ(a.searcher, 1);
  EXPECT_DOUBLE_EQ(a.start, 10.0);
  ASSERT_TRUE(a.found.has_value());
  EXPECT_DOUBLE_EQ(*a.found, 14.0);
  EXPECT_EQ(a.found_by, 2);
  EXPECT_NEAR(a.search_time, 4.0, 1e-12);
  const TargetLoss& b = t.losses()[1];
  EXPECT_EQ(b.target, 4);
  EXPECT_FALSE(b.found.has_value());
  EXPECT_NEAR(b.search_time, 10.0, 1e-12);

  const LossSummary s = t.summary();
  EXPECT_EQ(s.losses, 2);
  EXPECT_EQ(s.found, 1);
  EXPECT_EQ(s.never_found, 1);
  EXPECT_NEAR(s.median_search, 4.0, 1e-12);
  EXPECT_NEAR(s.max_search, 10.0, 1e-12);
}

TEST(LossTracker, ASearcherThatHasNotHeardOfASightingYetIsNoNewLoss) {
  // Target 3 is seen at t = 5.0 (reported at 5.1); the searcher learns of it a tick later and
  // still says searching at 5.1 and 5.2: that closes the loss, it does not open another.
  LossTracker t(0.1);
  t.record({state(1, 4.0, UavMode::searching, 3)});
  t.record({state(1, 5.1, UavMode::searching, 3), state(2, 5.1, UavMode::pursuing, 1, {seen(3, 5.0)})});
  t.record({state(1, 5.2, UavMode::searching, 3), state(2, 5.2, UavMode::pursuing, 1)});
  t.record({state(1, 5.3, UavMode::pursuing, 2), state(2, 5.3, UavMode::pursuing, 1)});
  t.finish(10.0);
  ASSERT_EQ(t.losses().size(), 1u);
  EXPECT_NEAR(t.losses()[0].search_time, 1.0, 1e-12);
  EXPECT_EQ(t.summary().never_found, 0);
}

TEST(LossTracker, TwoSearchersOfOneTargetAreOneLoss) {
  LossTracker t(0.1);
  t.record({state(2, 3.0, UavMode::searching, 7), state(1, 3.0, UavMode::searching, 7)});
  t.finish(4.0);
  ASSERT_EQ(t.losses().size(), 1u);
  EXPECT_EQ(t.losses()[0].searcher, 1);  // the smaller id, whatever the order of the states
}

}  // namespace
}  // namespace uavcov
