// The link model: closed forms checked against hand-derived values, the random parts against
// their probabilities over many ticks, and purity (the same answer whatever order one asks in).
#include "link_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace uavcov {
namespace {

CommSpec comm() {
  CommSpec c;
  c.enabled = true;
  return c;
}

// Fraction of ticks 0 ... n - 1 at which the message from 1 to 2 is lost.
double lost_fraction(const LinkModel& model, Tick n, double distance = 0.0) {
  LinkChannel channel(model, 1, 2);
  Tick lost = 0;
  for (Tick t = 0; t < n; ++t) lost += channel.deliver(t, LinkTraffic::state, distance) ? 0 : 1;
  return static_cast<double>(lost) / static_cast<double>(n);
}

TEST(LinkModel, PerfectLinksDeliverEverythingAtOnce) {
  const LinkModel model(comm(), 7);
  LinkChannel channel(model, 1, 2);
  for (Tick t = 0; t < 1000; ++t) {
    const auto due = channel.deliver(t, LinkTraffic::state, 1e6);
    ASSERT_TRUE(due);
    EXPECT_EQ(*due, t);
  }
}

TEST(LinkModel, IndependentLossDropsItsFraction) {
  CommSpec c = comm();
  c.loss = 0.3;
  // 200 000 draws: the standard error of the fraction is sqrt(0.21 / 2e5) = 0.001.
  EXPECT_NEAR(lost_fraction(LinkModel(c, 1), 200000), 0.3, 0.005);
  c.loss = 1.0;
  EXPECT_EQ(lost_fraction(LinkModel(c, 1), 1000), 1.0);
  c.loss = 0.0;
  EXPECT_EQ(lost_fraction(LinkModel(c, 1), 1000), 0.0);
}

TEST(LinkModel, DecisionsArePureFunctionsOfSeedTickAndLink) {
  CommSpec c = comm();
  c.loss = 0.5;
  c.burst = {5.0, 0.3, 0.0, 1.0};
  c.latency = {1, 4};
  const LinkModel a(c, 42);
  const LinkModel b(c, 42);
  LinkChannel forwards(a, 3, 1);
  std::vector<std::optional<Tick>> first;
  for (Tick t = 0; t < 400; ++t) first.push_back(forwards.deliver(t, LinkTraffic::state, 0.0));
  // Asked backwards, from another model object: the same answers.
  LinkChannel backwards(b, 3, 1);
  for (Tick t = 399; t >= 0; --t) {
    EXPECT_EQ(backwards.deliver(t, LinkTraffic::state, 0.0), first[static_cast<std::size_t>(t)]) << t;
  }
  // Another seed, another link or the other direction: other answers.
  const auto differs = [&](const LinkModel& m, UavId from, UavId to) {
    LinkChannel other(m, from, to);
    int same = 0;
    for (Tick t = 0; t < 400; ++t) {
      same += other.deliver(t, LinkTraffic::state, 0.0) == first[static_cast<std::size_t>(t)];
    }
    return same < 300;
  };
  EXPECT_TRUE(differs(LinkModel(c, 43), 3, 1));
  EXPECT_TRUE(differs(a, 1, 3));
  EXPECT_TRUE(differs(a, 3, 2));
}

TEST(LinkModel, StatesAndSnapshotsOfOneTickAreSeparatePackets) {
  CommSpec c = comm();
  c.loss = 0.5;
  const LinkModel model(c, 5);
  LinkChannel channel(model, 1, 2);
  int both_lost = 0;
  constexpr int kTicks = 100000;
  for (Tick t = 0; t < kTicks; ++t) {
    both_lost += !channel.deliver(t, LinkTraffic::state, 0.0) &&
                 !channel.deliver(t, LinkTraffic::snapshot, 0.0);
  }
  // Independent: both lost a quarter of the time (standard error 0.0014), not half.
  EXPECT_NEAR(static_cast<double>(both_lost) / kTicks, 0.25, 0.006);
}

TEST(LinkModel, GilbertElliottTransitionsFollowFromSpellLengthAndBadFraction) {
  CommSpec c = comm();
  c.burst = {4.0, 0.2, 0.0, 1.0};
  const LinkModel model(c, 3);
  // r = 1 / L = 0.25; p = f r / (1 - f) = 0.2 * 0.25 / 0.8 = 0.0625.
  EXPECT_DOUBLE_EQ(model.p_bad_to_good(), 0.25);
  EXPECT_DOUBLE_EQ(model.p_good_to_bad(), 0.0625);
  // Over a long walk: the bad fraction, and spells of 4 ticks on average.
  LinkChannel channel(model, 2, 1);
  constexpr Tick kTicks = 400000;
  Tick bad = 0;
  Tick spells = 0;
  bool was_bad = false;
  for (Tick t = 0; t < kTicks; ++t) {
    const bool b = channel.bad_at(t);
    bad += b;
    spells += b && !was_bad;
    was_bad = b;
    // loss_bad 1, loss_good 0: lost exactly in the bad state.
    ASSERT_EQ(!channel.deliver(t, LinkTraffic::state, 0.0), b) << t;
  }
  EXPECT_NEAR(static_cast<double>(bad) / kTicks, 0.2, 0.01);
  EXPECT_NEAR(static_cast<double>(bad) / static_cast<double>(spells), 4.0, 0.15);
  // The cached walk agrees with the pure one.
  for (Tick t : {Tick{0}, Tick{1}, Tick{17}, Tick{999}}) {
    EXPECT_EQ(model.bad_at(2, 1, t), LinkChannel(model, 2, 1).bad_at(t)) << t;
  }
}

TEST(LinkModel, DiskRangeDeliversUpToItsRadius) {
  CommSpec c = comm();
  c.range.kind = RangeKind::disk;
  c.range.radius = 50.0;
  const LinkModel model(c, 1);
  EXPECT_EQ(lost_fraction(model, 100, 49.9), 0.0);
  EXPECT_EQ(lost_fraction(model, 100, 50.0), 0.0);
  EXPECT_EQ(lost_fraction(model, 100, 50.01), 1.0);
}

TEST(LinkModel, LogDistancePathLossAgainstTheThreshold) {
  CommSpec c = comm();
  c.range.kind = RangeKind::log_distance;
  c.range.tx_power_dbm = 20.0;
  c.range.reference_loss_db = 40.0;
  c.range.exponent = 3.0;
  c.range.threshold_dbm = -80.0;
  const LinkModel model(c, 1);
  // 20 - (40 + 30 log10(100)) = -80 dBm at 100 m: the edge; 10 m: -50 dBm; inside 1 m: -20 dBm.
  EXPECT_DOUBLE_EQ(model.received_power_dbm(100.0), -80.0);
  EXPECT_DOUBLE_EQ(model.received_power_dbm(10.0), -50.0);
  EXPECT_DOUBLE_EQ(model.received_power_dbm(0.2), -20.0);
  EXPECT_EQ(lost_fraction(model, 100, 99.0), 0.0);
  EXPECT_EQ(lost_fraction(model, 100, 100.0), 0.0);
  EXPECT_EQ(lost_fraction(model, 100, 101.0), 1.0);
}

TEST(LinkModel, ShadowingMakesDeliveryAGaussianTailOfTheMargin) {
  CommSpec c = comm();
  c.range.kind = RangeKind::log_distance;
  c.range.tx_power_dbm = 20.0;
  c.range.reference_loss_db = 40.0;
  c.range.exponent = 3.0;
  c.range.threshold_dbm = -80.0;
  c.range.shadowing_db = 6.0;
  const LinkModel model(c, 9);
  // At the edge, half are lost. At 10^(66/30) = 158.5 m the power is -86 dBm, one sigma
  // short: delivered with P(X <= -6 dB) = Phi(-1) = 0.1587. At 63.1 m (-74 dBm, one sigma to
  // spare), lost with 0.1587.
  constexpr Tick kTicks = 100000;  // standard error at most 0.0016
  EXPECT_NEAR(lost_fraction(model, kTicks, 100.0), 0.5, 0.008);
  EXPECT_NEAR(lost_fraction(model, kTicks, std::pow(10.0, 66.0 / 30.0)), 1.0 - 0.1587, 0.008);
  EXPECT_NEAR(lost_fraction(model, kTicks, std::pow(10.0, 54.0 / 30.0)), 0.1587, 0.008);
}

TEST(LinkModel, LatencyIsFixedPlusAUniformJitter) {
  CommSpec c = comm();
  c.latency = {2, 3};
  const LinkModel model(c, 11);
  LinkChannel channel(model, 1, 2);
  std::vector<int> count(4, 0);
  constexpr int kTicks = 40000;
  for (Tick t = 0; t < kTicks; ++t) {
    const auto due = channel.deliver(t, LinkTraffic::state, 0.0);
    ASSERT_TRUE(due);
    const Tick extra = *due - t - 2;
    ASSERT_GE(extra, 0);
    ASSERT_LE(extra, 3);
    ++count[static_cast<std::size_t>(extra)];
  }
  for (int n : count) EXPECT_NEAR(static_cast<double>(n) / kTicks, 0.25, 0.01);
}

TEST(LinkModel, LossesCombine) {
  CommSpec c = comm();
  c.loss = 0.5;
  c.burst = {10.0, 0.5, 0.0, 1.0};
  // Independent halves: 1 - 0.5 * 0.5 = 0.75 lost.
  EXPECT_NEAR(lost_fraction(LinkModel(c, 2), 400000), 0.75, 0.01);
}

}  // namespace
}  // namespace uavcov
