// The split of the targets the rollout team agrees on (team_partition.hpp): who proposes, what
// it proposes, and UAVs planning inside the proposer's split as the lockstep clock
// delivers it, with a late joiner and a lost proposer.
#include "team_partition.hpp"

#include "briefing.hpp"
#include "test_support.hpp"
#include "uav_agent.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <vector>

namespace uavcov {
namespace {

using test::stationary_target;
using test::uav_at;

UavState heard(UavId id) {
  UavState s;
  s.uav = id;
  return s;
}

std::function<Vec2(double)> standing(const Vec2& where) {
  return [where](double) { return where; };
}

RolloutTarget target(TargetId id, const Vec2& where) {
  RolloutTarget t;
  t.id = id;
  t.last_seen = 0.0;
  t.predict = standing(where);
  return t;
}

// Two UAVs on the line y = 50 at x = 10 and 90, targets A (20, 50) and B (80, 50) next to each,
// and C at x = 50.5, a metre nearer to UAV 2's target B than to UAV 1's target A: the best
// split gives C to UAV 2, by about a metre of tour over giving it to UAV 1.
RolloutProblem near_tie() {
  RolloutProblem p;
  p.self = 1;
  p.time = 0.0;
  p.limits.vmax = 1.0;
  p.limits.umax = 0.2;
  p.limits.reach = 18.0;
  p.limits.horizon = 120.0;
  p.uavs = {{1, Vec2(10.0, 50.0), Vec2(1.0, 0.0), kNoTarget},
            {2, Vec2(90.0, 50.0), Vec2(-1.0, 0.0), kNoTarget}};
  p.targets = {target(1, Vec2(20.0, 50.0)), target(2, Vec2(80.0, 50.0)),
               target(3, Vec2(50.5, 50.0))};
  return p;
}

TEST(PartitionProposer, IsTheSmallestIdHeardOrTheUavItself) {
  EXPECT_EQ(partition_proposer(2, {heard(3), heard(1)}), 1);
  EXPECT_EQ(partition_proposer(2, {heard(3)}), 2);
  EXPECT_EQ(partition_proposer(2, {}), 2);
}

TEST(PartitionRows, ConvertOwnerIdsToProblemRowsAndBack) {
  const RolloutProblem p = near_tie();
  EXPECT_EQ(partition_rows({2, 0, 1}, p), (std::vector<int>{1, -1, 0}));
  EXPECT_EQ(partition_owners({1, -1, 0}, p), (std::vector<UavId>{2, 0, 1}));
  // An owner the problem does not hold (a lost UAV) owns nothing; a list of other targets gives
  // nobody anything.
  EXPECT_EQ(partition_rows({7, 2, 1}, p), (std::vector<int>{-1, 1, 0}));
  EXPECT_EQ(partition_rows({1, 2}, p), (std::vector<int>{-1, -1, -1}));
}

TEST(ProposePartition, SearchesOnFromTheCurrentSplitOrAfresh) {
  const RolloutProblem p = near_tie();
  const std::vector<int> best = balanced_partition(p);
  ASSERT_EQ(best, (std::vector<int>{0, 1, 1}));  // C to UAV 2
  // GIVEN the team flies the split with C at UAV 1, a metre worse: the proposer moves C.
  EXPECT_EQ(propose_partition(p, {0, 1, 0}), best);
  // All three targets at UAV 1 while UAV 2 waits: replaced.
  EXPECT_EQ(propose_partition(p, {0, 0, 0}), best);
  // The best split stays; no split yet, or one with a target of nobody's, is a fresh one.
  EXPECT_EQ(propose_partition(p, best), best);
  EXPECT_EQ(propose_partition(p, {}), best);
  EXPECT_EQ(propose_partition(p, {0, -1, 0}), best);
}

TEST(ProposalDue, EveryHalfSecondCountedFromTickZero) {
  for (Tick k = 0; k <= 20; ++k) EXPECT_EQ(proposal_due(k, 0.1), k % 5 == 0) << "tick " << k;
  // Ticks of 0.3 s: every other one (0.5 s rounds to 2 ticks); of 1 s or more: every one.
  EXPECT_TRUE(proposal_due(4, 0.3));
  EXPECT_FALSE(proposal_due(5, 0.3));
  for (Tick k = 0; k <= 3; ++k) EXPECT_TRUE(proposal_due(k, 1.0));
}

class AgreedPartition : public ::testing::Test {
 protected:
  AgreedPartition() {
    Scenario s = test::paper_scenario(Algorithm::rollout);
    s.uavs = {uav_at(1, Vec2(10.0, 50.0)), uav_at(2, Vec2(90.0, 50.0)),
              uav_at(3, Vec2(50.0, 95.0))};
    s.targets = {stationary_target(1, Vec2(20.0, 20.0)), stationary_target(2, Vec2(80.0, 20.0)),
                 stationary_target(3, Vec2(50.0, 50.0)), stationary_target(4, Vec2(20.0, 80.0)),
                 stationary_target(5, Vec2(80.0, 80.0))};
    mission_ = make_mission(s);
  }

  static CameraFrame frame(UavId uav, Tick k) {
    CameraFrame f;
    f.uav = uav;
    f.tick = k;
    f.time = 0.1 * static_cast<double>(k);
    return f;
  }

  // Ticks 0 .. ticks - 1 of UAVs 1 and 2, each hearing the other's state of the tick before;
  // s1 and s2 end as their last states.
  static void fly_in_lockstep(UavAgent& one, UavAgent& two, UavState& s1, UavState& s2,
                              Tick ticks) {
    for (Tick k = 0; k < ticks; ++k) {
      const UavState n1 = one.step(frame(1, k), {s2});
      s2 = two.step(frame(2, k), {s1});
      s1 = n1;
    }
  }

  Mission mission_;
};

TEST_F(AgreedPartition, EveryUavPlansInsideTheSplitTheProposerSent) {
  UavAgent one(mission_, 1), two(mission_, 2);
  UavState s1 = one.initial_state(), s2 = two.initial_state();
  // Tick 0: UAV 1, the smallest id, proposes; UAV 2 sends no split.
  UavState n1 = one.step(frame(1, 0), {s2});
  UavState n2 = two.step(frame(2, 0), {s1});
  ASSERT_EQ(n1.partition.size(), 5u);
  EXPECT_TRUE(n2.partition.empty());
  EXPECT_TRUE(std::all_of(n1.partition.begin(), n1.partition.end(),
                          [](UavId owner) { return owner == 1 || owner == 2; }));
  // Tick 1: both plan inside the split of UAV 1's tick-0 state, the one the clock delivered.
  const std::vector<UavId> sent = n1.partition;
  s1 = n1;
  s2 = n2;
  n1 = one.step(frame(1, 1), {s2});
  n2 = two.step(frame(2, 1), {s1});
  EXPECT_EQ(one.agreed_partition(), sent);
  EXPECT_EQ(two.agreed_partition(), sent);
  // Ticks 2-50: the split adopted is always the one the proposer sent a tick before.
  for (Tick k = 2; k <= 50; ++k) {
    s1 = n1;
    s2 = n2;
    n1 = one.step(frame(1, k), {s2});
    n2 = two.step(frame(2, k), {s1});
    ASSERT_EQ(one.agreed_partition(), s1.partition) << "tick " << k;
    ASSERT_EQ(two.agreed_partition(), s1.partition) << "tick " << k;
    ASSERT_TRUE(n2.partition.empty());
  }
}

TEST_F(AgreedPartition, ALateJoinerAdoptsTheSplitAndTheProposerSplitsAgainForIt) {
  UavAgent one(mission_, 1), two(mission_, 2);
  UavState s1 = one.initial_state(), s2 = two.initial_state();
  fly_in_lockstep(one, two, s1, s2, 3);
  ASSERT_TRUE(std::none_of(s1.partition.begin(), s1.partition.end(),
                           [](UavId owner) { return owner == 3; }));
  // UAV 3 joins at tick 3: it adopts UAV 1's split at once, and UAV 1, hearing a new teammate,
  // proposes a split that gives UAV 3 a part.
  UavAgent three(mission_, 3);
  const UavState n3 = three.step(frame(3, 3), {s1, s2});
  EXPECT_EQ(three.agreed_partition(), s1.partition);
  EXPECT_TRUE(n3.partition.empty());
  const UavState n1 = one.step(frame(1, 3), {s2, three.initial_state()});
  EXPECT_TRUE(std::any_of(n1.partition.begin(), n1.partition.end(),
                          [](UavId owner) { return owner == 3; }));
}

TEST_F(AgreedPartition, WhenTheProposerIsLostTheNextSmallestIdProposesAtOnce) {
  UavAgent one(mission_, 1), two(mission_, 2);
  UavState s1 = one.initial_state(), s2 = two.initial_state();
  fly_in_lockstep(one, two, s1, s2, 3);
  ASSERT_TRUE(s2.partition.empty());
  // UAV 1 is no longer heard: UAV 2 proposes in the same tick, every target its own.
  s2 = two.step(frame(2, 3), {});
  EXPECT_EQ(s2.partition, std::vector<UavId>(5, 2));
  // And the next tick plans inside it.
  two.step(frame(2, 4), {});
  EXPECT_EQ(two.agreed_partition(), std::vector<UavId>(5, 2));
}

TEST_F(AgreedPartition, TheProposerKeepsItsSplitBetweenProposals) {
  UavAgent one(mission_, 1), two(mission_, 2);
  const UavState s2 = two.initial_state();
  UavState s1 = one.step(frame(1, 0), {s2});
  const std::vector<UavId> split = s1.partition;
  ASSERT_TRUE(std::any_of(split.begin(), split.end(), [](UavId owner) { return owner == 2; }));
  // GIVEN UAV 2 is heard far away from tick 1 on: a fresh split would give UAV 1 everything
  UavState far = s2;
  far.position = Vec2(600.0, 600.0);
  // THEN ticks 1-4 still send the split of tick 0, and tick 5 (0.5 s of 0.1 s ticks) the new one
  for (Tick k = 1; k <= 4; ++k) {
    s1 = one.step(frame(1, k), {far});
    ASSERT_EQ(s1.partition, split) << "tick " << k;
  }
  s1 = one.step(frame(1, 5), {far});
  EXPECT_EQ(s1.partition, std::vector<UavId>(5, 1));
}

TEST_F(AgreedPartition, ATeamChangeBetweenProposalsIsSplitForAtOnce) {
  UavAgent one(mission_, 1), two(mission_, 2);
  UavState s1 = one.step(frame(1, 0), {two.initial_state()});
  ASSERT_TRUE(std::any_of(s1.partition.begin(), s1.partition.end(),
                          [](UavId owner) { return owner == 2; }));
  // UAV 2 is no longer heard at tick 1, between two proposals: its targets go at once.
  s1 = one.step(frame(1, 1), {});
  EXPECT_EQ(s1.partition, std::vector<UavId>(5, 1));
}

TEST_F(AgreedPartition, OtherAlgorithmsSendNoSplit) {
  Mission voronoi = mission_;
  voronoi.scenario.algorithm = Algorithm::voronoi;
  UavAgent one(voronoi, 1);
  const UavState n1 = one.step(frame(1, 0), {});
  EXPECT_TRUE(n1.partition.empty());
  EXPECT_TRUE(one.agreed_partition().empty());
}

}  // namespace
}  // namespace uavcov
