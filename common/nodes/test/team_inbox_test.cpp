// The receiver's bookkeeping that the in-process loop runs every tick (team_inbox, trust): the
// duplicate window, the latency queue, the poses kept without their sightings, the frame log.
// Its buffers are reused from tick to tick; these pin down that the answers are those of the
// plain containers they replaced (a set of sequence numbers, a multimap by due tick).
#include "scenario_loader.hpp"
#include "team_inbox.hpp"
#include "trust.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace uavcov::nodes {
namespace {

Scenario fig9(const std::vector<std::string>& overrides = {}) {
  return load_scenario_file(std::string(UAVCOV_SCENARIO_DIR) + "/fig9.yaml", overrides);
}

UavState state_of(UavId uav, Tick tick, std::uint64_t sequence, double x = 100.0) {
  UavState s;
  s.uav = uav;
  s.tick = tick;
  s.time = 0.1 * static_cast<double>(tick);
  s.position = Vec2(x, 200.0);
  s.sequence = sequence;
  return s;
}

Observation sighting(TargetId target, double x) {
  Observation o;
  o.target = target;
  o.time = 1.0;
  o.position = Vec2(x, 1.0);
  return o;
}

std::int64_t received_from(const TeamInbox& inbox, UavId from) {
  for (const LinkReceipt& r : inbox.receipts()) {
    if (r.from == from) return r.received;
  }
  return 0;
}

TEST(TeamInbox, AStateOfferedTwiceIsOneMessage) {
  TeamInbox inbox(fig9(), 1);
  const Vec2 own(0.0, 0.0);
  EXPECT_TRUE(inbox.offer(state_of(2, 1, 1), 1, own));
  EXPECT_TRUE(inbox.offer(state_of(2, 1, 1), 1, own));  // a clock that relays it again
  inbox.team_at(1);
  EXPECT_EQ(received_from(inbox, 2), 1);
  EXPECT_TRUE(inbox.offer(state_of(2, 2, 2), 2, own));
  // Without a link model the links are only measured: the decisions take the states as they came.
  ASSERT_FALSE(inbox.modelled());
  EXPECT_TRUE(inbox.team_at(2).empty());
  EXPECT_EQ(received_from(inbox, 2), 2);
  EXPECT_TRUE(inbox.holds(2));
}

TEST(TeamInbox, DuplicatesAreToldAmongTheNewest256SequenceNumbers) {
  TeamInbox inbox(fig9(), 1);
  const Vec2 own(0.0, 0.0);
  // 600 states, one a tick: more than the window holds, so that it drops its oldest in batches.
  for (std::uint64_t n = 1; n <= 600; ++n) {
    inbox.offer(state_of(2, static_cast<Tick>(n), n), static_cast<Tick>(n), own);
    inbox.team_at(static_cast<Tick>(n));
  }
  ASSERT_EQ(received_from(inbox, 2), 600);
  // Inside the window (the newest 256: 345 ... 600) a number again is a duplicate...
  for (const std::uint64_t again : {600u, 500u, 345u}) {
    inbox.offer(state_of(2, 600, again), 600, own);
    inbox.team_at(600);
    EXPECT_EQ(received_from(inbox, 2), 600) << again;
  }
  // ... and an older one is taken for new, as a set trimmed to the newest 256 takes it (and
  // forgets it at once, so that it is new again the next time).
  for (const std::uint64_t older : {344u, 344u, 10u}) {
    const std::int64_t before = received_from(inbox, 2);
    inbox.offer(state_of(2, 600, older), 600, own);
    inbox.team_at(600);
    EXPECT_EQ(received_from(inbox, 2), before + 1) << older;
  }
  // A number missed earlier inside the window, offered late, is new once and then a duplicate.
  TeamInbox gaps(fig9(), 1);
  for (std::uint64_t n = 2; n <= 600; n += 2) gaps.offer(state_of(2, 1, n), 1, own);
  gaps.team_at(1);
  ASSERT_EQ(received_from(gaps, 2), 300);  // the newest 256 kept: 90, 92, ... 600
  gaps.offer(state_of(2, 1, 301), 1, own);
  gaps.offer(state_of(2, 1, 301), 1, own);
  gaps.team_at(1);
  EXPECT_EQ(received_from(gaps, 2), 301);
  // 301 pushed the oldest kept (90) out of the window: it counts as new now; 92 is still kept.
  gaps.offer(state_of(2, 1, 90), 1, own);
  gaps.offer(state_of(2, 1, 92), 1, own);
  gaps.team_at(1);
  EXPECT_EQ(received_from(gaps, 2), 302);
}

TEST(TeamInbox, HeldStatesComeInWhenDueInTheOrderOffered) {
  // Fixed latency of 3 ticks: each state is due 3 ticks after it reached the UAV.
  TeamInbox inbox(fig9({"comm.latency.fixed_ticks=3"}), 1);
  const Vec2 own(0.0, 0.0);
  for (Tick k = 1; k <= 4; ++k) {
    UavState s = state_of(2, k, static_cast<std::uint64_t>(k), 100.0 + static_cast<double>(k));
    s.observed = {sighting(static_cast<TargetId>(k), static_cast<double>(k))};
    ASSERT_TRUE(inbox.offer(s, k, own));
  }
  EXPECT_TRUE(inbox.team_at(3).empty());  // nothing due yet
  const std::vector<UavState> at4 = inbox.team_at(4);
  ASSERT_EQ(at4.size(), 1u);
  EXPECT_EQ(at4[0].tick, 1);
  ASSERT_EQ(at4[0].observed.size(), 1u);
  EXPECT_EQ(at4[0].observed[0].target, 1);
  // Two ticks at once: the newest pose, the sightings of both in the order they came.
  const std::vector<UavState> at6 = inbox.team_at(6);
  ASSERT_EQ(at6.size(), 1u);
  EXPECT_EQ(at6[0].tick, 3);
  ASSERT_EQ(at6[0].observed.size(), 2u);
  EXPECT_EQ(at6[0].observed[0].target, 2);
  EXPECT_EQ(at6[0].observed[1].target, 3);
  // The last one, then nothing new: the pose stays, without sightings (handed on already).
  EXPECT_EQ(inbox.team_at(7).at(0).observed.size(), 1u);
  const std::vector<UavState> at8 = inbox.team_at(8);
  ASSERT_EQ(at8.size(), 1u);
  EXPECT_EQ(at8[0].tick, 4);
  EXPECT_TRUE(at8[0].observed.empty());
  // A forgotten teammate's held states go with it, and the slots serve the next ones.
  ASSERT_TRUE(inbox.offer(state_of(2, 9, 9), 9, own));
  inbox.forget(2);
  EXPECT_TRUE(inbox.team_at(12).empty());
  EXPECT_EQ(received_from(inbox, 2), 4);
  ASSERT_TRUE(inbox.offer(state_of(2, 13, 13), 13, own));
  EXPECT_EQ(inbox.team_at(16).at(0).tick, 13);
}

TEST(AssignPose, CopiesEveryFieldButTheSightings) {
  UavState from = state_of(3, 7, 11);
  from.heading = Vec2(0.6, 0.8);
  from.speed = 4.0;
  from.turn_rate = -0.2;
  from.pursuit = 5;
  from.pursuit_since = 0.3;
  from.mode = UavMode::pursuing;
  from.partition = {1, 2, 3};
  from.observed = {sighting(1, 1.0), sighting(2, 2.0)};
  UavState to = state_of(9, 1, 1);
  to.observed = {sighting(4, 4.0)};
  assign_pose(to, from);
  UavState expected = from;
  expected.observed.clear();
  EXPECT_EQ(to, expected);
}

TEST(FrameLog, ChecksAStateAgainstItsOwnFrameAmongThoseKept) {
  FrameLog log;
  for (Tick k = 0; k < 3 * kFramesKept; ++k) {
    CameraFrame f;
    f.uav = 1;
    f.tick = k;
    f.seen = {sighting(1, static_cast<double>(k))};
    log.add(f);
  }
  const Tick newest = 3 * kFramesKept - 1;
  const auto seen_at = [](Tick k) { return std::vector<Observation>{sighting(1, static_cast<double>(k))}; };
  EXPECT_EQ(log.check(1, newest + 1, seen_at(newest)), FrameLog::Verdict::verified);
  EXPECT_EQ(log.check(1, newest, seen_at(newest - 1)), FrameLog::Verdict::verified);
  EXPECT_EQ(log.check(1, newest, seen_at(newest)), FrameLog::Verdict::mismatch);
  const Tick oldest = newest - kFramesKept + 1;
  EXPECT_EQ(log.check(1, oldest + 1, seen_at(oldest)), FrameLog::Verdict::verified);
  EXPECT_EQ(log.check(1, oldest, seen_at(oldest - 1)), FrameLog::Verdict::earlier);
  EXPECT_EQ(log.check(1, newest + 2, seen_at(newest + 1)), FrameLog::Verdict::later);
  EXPECT_EQ(log.check(2, 5, seen_at(4)), FrameLog::Verdict::later);
  EXPECT_EQ(log.check(1, 5, {}), FrameLog::Verdict::verified);
}

}  // namespace
}  // namespace uavcov::nodes
