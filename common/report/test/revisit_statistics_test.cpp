// Visits and revisit gaps from a coverage log; nearest-rank percentile.
#include "revisit_statistics.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <tuple>
#include <vector>

namespace uavcov {
namespace {

using Row = std::vector<std::vector<UavId>>;

// A hand-made log of three targets (ids 1, 2, 3) over ticks 0..20 of 0.5 s (t = 0 .. 10 s), with
// tick 13 missing (the monitor missed it):
//   target 1: seen at ticks 0, 1, 2 (by UAV 1, and UAV 3 at tick 1), 8 (UAV 2), 9 (UAV 1),
//             12, 14 (UAV 1; 13 is missing, so these are two visits), 19, 20 (UAV 2).
//   target 2: seen at ticks 5, 6 (UAV 2), never again.
//   target 3: never seen.
RevisitTracker hand_log() {
  RevisitTracker r({1, 2, 3}, 0.0);
  for (Tick k = 0; k <= 20; ++k) {
    if (k == 13) continue;
    Row row(3);
    if (k <= 2 || k == 9 || k == 12 || k == 14) row[0] = {1};
    if (k == 1) row[0] = {3, 1};
    if (k == 8 || k >= 19) row[0] = {2};
    if (k == 5 || k == 6) row[1] = {2};
    r.record(k, 0.5 * static_cast<double>(k), row);
  }
  r.finish(10.0);
  return r;
}

TEST(RevisitTracker, VisitsOfAHandMadeLog) {
  const RevisitTracker r = hand_log();
  // Visits, ordered by start then target:
  //   T1 [0, 1.0], T2 [2.5, 3.0], T1 [4.0, 4.5], T1 [6.0, 6.0], T1 [7.0, 7.0], T1 [9.5, 10.0].
  const std::vector<Visit>& v = r.visits();
  ASSERT_EQ(v.size(), 6u);
  const std::vector<std::tuple<TargetId, double, double>> expected = {
      {1, 0.0, 1.0}, {2, 2.5, 3.0}, {1, 4.0, 4.5}, {1, 6.0, 6.0}, {1, 7.0, 7.0}, {1, 9.5, 10.0}};
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(v[i].target, std::get<0>(expected[i])) << "visit " << i;
    EXPECT_EQ(v[i].start, std::get<1>(expected[i])) << "visit " << i;
    EXPECT_EQ(v[i].end, std::get<2>(expected[i])) << "visit " << i;
  }
  // Every UAV that saw it during the visit, sorted and without repeats.
  EXPECT_EQ(v[0].uavs, (std::vector<UavId>{1, 3}));
  EXPECT_EQ(v[1].uavs, (std::vector<UavId>{2}));
  EXPECT_EQ(v[2].uavs, (std::vector<UavId>{1, 2}));
  EXPECT_EQ(v[5].uavs, (std::vector<UavId>{2}));
}

TEST(RevisitTracker, GapsOfAHandMadeLog) {
  const RevisitTracker r = hand_log();
  // Ordered by target then start:
  //   T1: 1.0 -> 4.0, 4.5 -> 6.0, 6.0 -> 7.0 (the missing tick 13 splits it), 7.0 -> 9.5,
  //       all interior; no leading gap (seen at t = 0), no trailing one (seen at the end).
  //   T2: 0 -> 2.5 leading, 3.0 -> 10 trailing.
  //   T3: 0 -> 10 never seen.
  struct G {
    TargetId target;
    double start, end;
    GapKind kind;
  };
  const std::vector<G> expected = {{1, 1.0, 4.0, GapKind::interior},
                                   {1, 4.5, 6.0, GapKind::interior},
                                   {1, 6.0, 7.0, GapKind::interior},
                                   {1, 7.0, 9.5, GapKind::interior},
                                   {2, 0.0, 2.5, GapKind::leading},
                                   {2, 3.0, 10.0, GapKind::trailing},
                                   {3, 0.0, 10.0, GapKind::never_seen}};
  const std::vector<Gap>& g = r.gaps();
  ASSERT_EQ(g.size(), expected.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g[i].target, expected[i].target) << "gap " << i;
    EXPECT_EQ(g[i].start, expected[i].start) << "gap " << i;
    EXPECT_EQ(g[i].end, expected[i].end) << "gap " << i;
    EXPECT_EQ(g[i].kind, expected[i].kind) << "gap " << i;
  }
}

TEST(RevisitTracker, StatisticsOfAHandMadeLog) {
  const RevisitTracker r = hand_log();
  const std::vector<TargetRevisitStats> s = r.stats();
  ASSERT_EQ(s.size(), 3u);
  // T1: gaps 3, 1.5, 1, 2.5: max 3, mean 8 / 4 = 2, p95 = rank ceil(0.95 * 4) = 4 of
  // [1, 1.5, 2.5, 3] = 3.
  EXPECT_EQ(s[0].id, 1);
  EXPECT_EQ(s[0].visits, 5);
  ASSERT_TRUE(s[0].first_visit.has_value());
  EXPECT_EQ(*s[0].first_visit, 0.0);
  EXPECT_EQ(s[0].gap_count, 4);
  EXPECT_DOUBLE_EQ(s[0].max_gap, 3.0);
  EXPECT_DOUBLE_EQ(s[0].mean_gap, 2.0);
  EXPECT_DOUBLE_EQ(s[0].p95_gap, 3.0);
  // T2: gaps 2.5 and 7: max 7, mean 4.75, p95 = rank ceil(1.9) = 2 = 7.
  EXPECT_EQ(s[1].visits, 1);
  EXPECT_EQ(*s[1].first_visit, 2.5);
  EXPECT_EQ(s[1].gap_count, 2);
  EXPECT_DOUBLE_EQ(s[1].max_gap, 7.0);
  EXPECT_DOUBLE_EQ(s[1].mean_gap, 4.75);
  EXPECT_DOUBLE_EQ(s[1].p95_gap, 7.0);
  // T3: never seen, one gap of the whole 10 s.
  EXPECT_EQ(s[2].visits, 0);
  EXPECT_FALSE(s[2].first_visit.has_value());
  EXPECT_EQ(s[2].gap_count, 1);
  EXPECT_DOUBLE_EQ(s[2].max_gap, 10.0);
  EXPECT_DOUBLE_EQ(s[2].mean_gap, 10.0);
  EXPECT_DOUBLE_EQ(s[2].p95_gap, 10.0);
  // tau (6): the largest gap of any target, the never-seen one's 10 s.
  EXPECT_DOUBLE_EQ(r.max_revisit(), 10.0);
}

TEST(RevisitTracker, TauWithoutTheNeverSeenTarget) {
  // Same log without target 3: tau is target 2's trailing 7 s.
  RevisitTracker r({1, 2}, 0.0);
  for (Tick k = 0; k <= 20; ++k) {
    Row row(2);
    if (k <= 2) row[0] = {1};
    if (k >= 18) row[0] = {1};
    if (k == 5 || k == 6) row[1] = {2};
    r.record(k, 0.5 * static_cast<double>(k), row);
  }
  r.finish(10.0);
  // T1: 1.0 -> 9.0 = 8 s. T2: 0 -> 2.5, 3 -> 10 (7 s). tau = 8.
  EXPECT_DOUBLE_EQ(r.max_revisit(), 8.0);
  EXPECT_DOUBLE_EQ(r.stats()[0].max_gap, 8.0);
  EXPECT_DOUBLE_EQ(r.stats()[1].max_gap, 7.0);
}

TEST(RevisitTracker, LateStartCountsFromTheStartOfObservation) {
  // Observation starts at 5 s; covered at 6 s only; finished at 8 s: leading 5 -> 6 (1 s),
  // trailing 6 -> 8 (2 s).
  RevisitTracker r({7}, 5.0);
  r.record(10, 5.0, {{}});
  r.record(11, 5.5, {{}});
  r.record(12, 6.0, {{4}});
  r.record(13, 6.5, {{}});
  r.finish(8.0);
  ASSERT_EQ(r.gaps().size(), 2u);
  EXPECT_EQ(r.gaps()[0].kind, GapKind::leading);
  EXPECT_DOUBLE_EQ(r.gaps()[0].length(), 1.0);
  EXPECT_EQ(r.gaps()[1].kind, GapKind::trailing);
  EXPECT_DOUBLE_EQ(r.gaps()[1].length(), 2.0);
  EXPECT_DOUBLE_EQ(r.max_revisit(), 2.0);
}

TEST(RevisitTracker, AlwaysCoveredHasNoGap) {
  RevisitTracker r({1}, 0.0);
  for (Tick k = 0; k <= 10; ++k) r.record(k, 0.1 * static_cast<double>(k), {{1}});
  r.finish(1.0);
  EXPECT_EQ(r.visits().size(), 1u);
  EXPECT_TRUE(r.gaps().empty());
  EXPECT_EQ(r.max_revisit(), 0.0);
  EXPECT_EQ(r.stats()[0].gap_count, 0);
}

TEST(RevisitTracker, FinishTwiceAddsNothing) {
  RevisitTracker r({1}, 0.0);
  r.record(0, 0.0, {{}});
  r.finish(5.0);
  r.finish(5.0);
  EXPECT_EQ(r.gaps().size(), 1u);
}

TEST(RevisitTracker, RowOfTheWrongSizeIsRejected) {
  RevisitTracker r({1, 2}, 0.0);
  EXPECT_THROW(r.record(0, 0.0, {{1}}), std::invalid_argument);
}

TEST(Percentile, NearestRank) {
  // Unsorted {35, 15, 50, 40, 20} sorted [15, 20, 35, 40, 50]; rank = ceil(p/100 * 5):
  // p5 -> 1 -> 15, p30 -> 2 -> 20, p50 -> 3 -> 35, p100 -> 5 -> 50.
  const std::vector<double> v = {35.0, 15.0, 50.0, 40.0, 20.0};
  EXPECT_EQ(percentile(v, 5.0), 15.0);
  EXPECT_EQ(percentile(v, 30.0), 20.0);
  EXPECT_EQ(percentile(v, 50.0), 35.0);
  EXPECT_EQ(percentile(v, 100.0), 50.0);
  // 1..20: p95 -> rank 19 -> 19 (not 20, which is what an off-by-one rank gives).
  std::vector<double> w;
  for (int i = 20; i >= 1; --i) w.push_back(i);
  EXPECT_EQ(percentile(w, 95.0), 19.0);
  EXPECT_EQ(percentile({}, 95.0), 0.0);
  EXPECT_EQ(percentile({4.0}, 95.0), 4.0);
}

}  // namespace
}  // namespace uavcov
