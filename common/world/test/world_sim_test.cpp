// The world: ground truth, coverage and the cameras' measurements.
#include "world_sim.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace uavcov {
namespace {

using test::stationary_target;

// R = 20 tan(pi/4) = 20 m. UAV 1 hovers at (50, 50).
//   target 5 (50, 69.99): 19.99 m from UAV 1, inside
//   target 3 (50, 70.01): 20.01 m, outside
//   target 4 (64, 64):    sqrt(14^2 + 14^2) = 19.80 m, inside
//   target 6 (65, 65):    21.21 m, outside
//   target 2:             a ccw circle of radius 5 round (50, 50) at 0.5 m/s, always inside
//   target 1 (14, 14):    outside for UAV 1 (50.9 m); 19.80 m from UAV 2 at (0, 0)
Scenario camera_scenario() {
  Scenario s = test::paper_scenario(Algorithm::voronoi);
  s.estimation.speed_error = 0.1;
  s.estimation.position_error = 0.5;
  s.uavs = {test::uav_at(1, Vec2(50.0, 50.0)), test::uav_at(2, Vec2(0.0, 0.0))};
  TargetSpec circling;
  circling.id = 2;
  circling.path.kind = PathKind::circle;
  circling.path.center = Vec2(50.0, 50.0);
  circling.path.radius = 5.0;
  circling.speed = 0.5;
  circling.speed_variation = 0.2;
  s.targets = {stationary_target(5, Vec2(50.0, 69.99)), stationary_target(3, Vec2(50.0, 70.01)),
               stationary_target(4, Vec2(64.0, 64.0)),  stationary_target(6, Vec2(65.0, 65.0)),
               circling,                                stationary_target(1, Vec2(14.0, 14.0))};
  return s;
}

const std::vector<UavPosition> kUavs = {{1, Vec2(50.0, 50.0)}, {2, Vec2(0.0, 0.0)}};

std::vector<TargetId> seen_ids(const CameraFrame& f) {
  std::vector<TargetId> ids;
  for (const Observation& o : f.seen) ids.push_back(o.target);
  std::sort(ids.begin(), ids.end());
  return ids;
}

const TargetTruth& truth_of(const std::vector<TargetTruth>& truth, TargetId id) {
  return *std::find_if(truth.begin(), truth.end(),
                       [&](const TargetTruth& t) { return t.target == id; });
}

TEST(WorldSim, TruthIsSortedByIdAndOnTheGround) {
  const WorldSim world(camera_scenario(), std::make_shared<FlatTerrain>());
  const std::vector<TargetTruth> truth = world.truth(30);
  ASSERT_EQ(truth.size(), 6u);
  for (std::size_t j = 0; j < truth.size(); ++j) {
    EXPECT_EQ(truth[j].target, static_cast<TargetId>(j + 1));
    EXPECT_EQ(truth[j].tick, 30);
    EXPECT_DOUBLE_EQ(truth[j].time, 3.0);
    EXPECT_EQ(truth[j].position.z(), 0.0);
  }
  EXPECT_EQ(truth[3].position.head<2>(), Vec2(64.0, 64.0));
  EXPECT_NEAR((truth[1].position.head<2>() - Vec2(50.0, 50.0)).norm(), 5.0, 1e-12);
}

TEST(ComputeCoverage, SeesExactlyTheTargetsWithinR) {
  const WorldSim world(camera_scenario(), std::make_shared<FlatTerrain>());
  const std::vector<TargetTruth> truth = world.truth(0);
  const TickCoverage c = compute_coverage(world.scenario().camera, world.terrain(), truth, kUavs);
  ASSERT_EQ(c.seen_by.size(), 6u);
  EXPECT_EQ(c.seen_by[0], (std::vector<UavId>{2}));  // target 1
  EXPECT_EQ(c.seen_by[1], (std::vector<UavId>{1}));  // target 2, circling
  EXPECT_TRUE(c.seen_by[2].empty());                 // target 3, 20.01 m
  EXPECT_EQ(c.seen_by[3], (std::vector<UavId>{1}));  // target 4, 19.80 m
  EXPECT_EQ(c.seen_by[4], (std::vector<UavId>{1}));  // target 5, 19.99 m
  EXPECT_TRUE(c.seen_by[5].empty());                 // target 6, 21.2 m
  for (const auto& o : c.occluded_for) EXPECT_TRUE(o.empty());
}

TEST(ComputeCoverage, TwoUavsSeeingTheSameTargetAreBothListed) {
  const std::vector<TargetTruth> truth = {{1, 0, 0.0, Vec3(45.0, 50.0, 0.0), Vec2::Zero()}};
  const TickCoverage c = compute_coverage(CameraSpec{}, FlatTerrain(), truth,
                                          {{1, Vec2(50.0, 50.0)}, {2, Vec2(40.0, 50.0)}});
  EXPECT_EQ(c.seen_by[0], (std::vector<UavId>{1, 2}));
}

// A terrain that hides everything: every target in a footprint is occluded.
class WallTerrain final : public Terrain {
 public:
  double height(const Vec2&) const override { return 0.0; }
  bool line_of_sight(const Vec3&, const Vec3&) const override { return false; }
  double max_height() const override { return 0.0; }
  double max_slope_angle() const override { return 0.0; }
};

TEST(ComputeCoverage, OccludedTargetsAreNotSeen) {
  const WorldSim world(camera_scenario(), std::make_shared<WallTerrain>());
  const std::vector<TargetTruth> truth = world.truth(0);
  const TickCoverage c = compute_coverage(world.scenario().camera, world.terrain(), truth, kUavs);
  for (const auto& s : c.seen_by) EXPECT_TRUE(s.empty());
  EXPECT_EQ(c.occluded_for[0], (std::vector<UavId>{2}));
  EXPECT_EQ(c.occluded_for[4], (std::vector<UavId>{1}));
  EXPECT_TRUE(c.occluded_for[2].empty());  // outside every footprint: not "occluded"
  const std::vector<CameraFrame> frames = world.camera_frames(0, truth, kUavs, c);
  EXPECT_TRUE(frames[0].seen.empty());
  EXPECT_EQ(frames[0].occluded, 3);  // targets 2, 4, 5
  EXPECT_EQ(frames[1].occluded, 1);  // target 1
}

TEST(CameraFrames, SeeTheCoveredTargetsWithBoundedErrors) {
  // Over 300 ticks (30 s): each frame holds exactly the covered targets; the position error is
  // at most position_error = 0.5 m, the velocity error at most epsilon = 0.1 m/s; and the errors
  // are really there (somewhere above half the bound).
  const WorldSim world(camera_scenario(), std::make_shared<FlatTerrain>());
  double worst_position = 0.0;
  double worst_velocity = 0.0;
  for (Tick k = 0; k < 300; ++k) {
    const std::vector<TargetTruth> truth = world.truth(k);
    const TickCoverage c =
        compute_coverage(world.scenario().camera, world.terrain(), truth, kUavs);
    const std::vector<CameraFrame> frames = world.camera_frames(k, truth, kUavs, c);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].uav, 1);
    EXPECT_EQ(frames[1].uav, 2);
    EXPECT_EQ(frames[0].tick, k);
    EXPECT_DOUBLE_EQ(frames[0].time, 0.1 * static_cast<double>(k));
    ASSERT_EQ(seen_ids(frames[0]), (std::vector<TargetId>{2, 4, 5})) << "tick " << k;
    ASSERT_EQ(seen_ids(frames[1]), (std::vector<TargetId>{1})) << "tick " << k;
    for (const CameraFrame& f : frames) {
      for (const Observation& o : f.seen) {
        const TargetTruth& t = truth_of(truth, o.target);
        EXPECT_EQ(o.time, f.time);
        const double dp = (o.position - t.position.head<2>()).norm();
        const double dv = (o.velocity - t.velocity).norm();
        ASSERT_LE(dp, 0.5) << "tick " << k << " target " << o.target;
        ASSERT_LE(dv, 0.1) << "tick " << k << " target " << o.target;
        worst_position = std::max(worst_position, dp);
        worst_velocity = std::max(worst_velocity, dv);
      }
    }
  }
  EXPECT_GT(worst_position, 0.25);
  EXPECT_GT(worst_velocity, 0.05);
}

TEST(CameraFrames, ExactMeasurementsWithoutErrors) {
  Scenario s = camera_scenario();
  s.estimation.speed_error = 0.0;
  s.estimation.position_error = 0.0;
  const WorldSim world(s, std::make_shared<FlatTerrain>());
  const std::vector<TargetTruth> truth = world.truth(17);
  const TickCoverage c = compute_coverage(s.camera, world.terrain(), truth, kUavs);
  for (const CameraFrame& f : world.camera_frames(17, truth, kUavs, c)) {
    for (const Observation& o : f.seen) {
      const TargetTruth& t = truth_of(truth, o.target);
      EXPECT_EQ(o.position, t.position.head<2>());
      EXPECT_EQ(o.velocity, t.velocity);
    }
  }
}

TEST(CameraFrames, SameWhateverTheUavOrderAndHoweverOftenAsked) {
  const WorldSim world(camera_scenario(), std::make_shared<FlatTerrain>());
  const std::vector<UavPosition> reversed = {kUavs[1], kUavs[0]};
  for (Tick k : {0, 1, 57, 299}) {
    const std::vector<TargetTruth> truth = world.truth(k);
    const TickCoverage c = compute_coverage(world.scenario().camera, world.terrain(), truth, kUavs);
    const TickCoverage cr =
        compute_coverage(world.scenario().camera, world.terrain(), truth, reversed);
    const std::vector<CameraFrame> a = world.camera_frames(k, truth, kUavs, c);
    const std::vector<CameraFrame> again = world.camera_frames(k, truth, kUavs, c);
    const std::vector<CameraFrame> r = world.camera_frames(k, truth, reversed, cr);
    for (std::size_t i = 0; i < 2; ++i) {
      const CameraFrame& other = r[1 - i];  // the same UAV in the reversed call
      ASSERT_EQ(a[i].uav, other.uav);
      ASSERT_EQ(a[i].seen.size(), other.seen.size());
      ASSERT_EQ(a[i].seen.size(), again[i].seen.size());
      for (std::size_t n = 0; n < a[i].seen.size(); ++n) {
        EXPECT_EQ(a[i].seen[n].target, other.seen[n].target);
        EXPECT_EQ(a[i].seen[n].position, other.seen[n].position);  // bit-identical
        EXPECT_EQ(a[i].seen[n].velocity, other.seen[n].velocity);
        EXPECT_EQ(a[i].seen[n].position, again[i].seen[n].position);
        EXPECT_EQ(a[i].seen[n].velocity, again[i].seen[n].velocity);
      }
    }
  }
}

TEST(CameraFrames, NoiseDiffersBetweenTicksAndBetweenUavs) {
  // Target at (25, 0) seen by UAV 1 at (20, 0) and UAV 2 at (30, 0): the two cameras' errors
  // are drawn independently, and tick 1's are not tick 0's.
  Scenario s = test::paper_scenario(Algorithm::voronoi);
  s.estimation.position_error = 0.5;
  s.uavs = {test::uav_at(1, Vec2(20.0, 0.0)), test::uav_at(2, Vec2(30.0, 0.0))};
  s.targets = {stationary_target(1, Vec2(25.0, 0.0))};
  const WorldSim world(s, std::make_shared<FlatTerrain>());
  const std::vector<UavPosition> uavs = {{1, Vec2(20.0, 0.0)}, {2, Vec2(30.0, 0.0)}};
  const auto frames_at = [&](Tick k) {
    const std::vector<TargetTruth> truth = world.truth(k);
    return world.camera_frames(k, truth, uavs, compute_coverage(s.camera, world.terrain(), truth, uavs));
  };
  const std::vector<CameraFrame> f0 = frames_at(0);
  const std::vector<CameraFrame> f1 = frames_at(1);
  ASSERT_EQ(f0[0].seen.size(), 1u);
  ASSERT_EQ(f0[1].seen.size(), 1u);
  EXPECT_NE(f0[0].seen[0].position, f0[1].seen[0].position);
  EXPECT_NE(f0[0].seen[0].position, f1[0].seen[0].position);
}

}  // namespace
}  // namespace uavcov

// ---- the overloads that fill a caller's buffers (issue 19) -----------------------------------

namespace uavcov {
namespace {

void expect_same_frames(const std::vector<CameraFrame>& a, const std::vector<CameraFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].uav, b[i].uav);
    EXPECT_EQ(a[i].tick, b[i].tick);
    EXPECT_EQ(a[i].time, b[i].time);
    EXPECT_EQ(a[i].occluded, b[i].occluded);
    ASSERT_EQ(a[i].seen.size(), b[i].seen.size());
    for (std::size_t n = 0; n < a[i].seen.size(); ++n) {
      EXPECT_EQ(a[i].seen[n].target, b[i].seen[n].target);
      EXPECT_EQ(a[i].seen[n].time, b[i].seen[n].time);
      EXPECT_EQ(a[i].seen[n].position, b[i].seen[n].position);
      EXPECT_EQ(a[i].seen[n].velocity, b[i].seen[n].velocity);
    }
  }
}

TEST(WorldSim, BuffersReusedFromTickToTickGiveWhatFreshCallsGive) {
  // GIVEN one set of buffers carried over 300 ticks, with a UAV that comes and goes (so a
  // buffer holds more frames, sightings and occlusions from an earlier tick than this one has)
  // WHEN truth, coverage and frames are written into them
  // THEN every tick equals the allocating calls exactly: nothing stale survives.
  const WorldSim world(camera_scenario(), std::make_shared<WallTerrain>());
  const WorldSim open_world(camera_scenario(), std::make_shared<FlatTerrain>());
  std::vector<TargetTruth> truth;
  TickCoverage coverage;
  std::vector<CameraFrame> frames;
  for (Tick k = 0; k < 300; ++k) {
    const WorldSim& w = k % 3 == 0 ? world : open_world;  // occlusions every third tick only
    const std::vector<UavPosition> uavs =
        k % 2 == 0 ? kUavs : std::vector<UavPosition>{{2, Vec2(52.0, 50.0)}};
    w.truth(k, truth);
    const std::vector<TargetTruth> fresh_truth = w.truth(k);
    ASSERT_EQ(truth.size(), fresh_truth.size());
    for (std::size_t j = 0; j < truth.size(); ++j) {
      EXPECT_EQ(truth[j].target, fresh_truth[j].target);
      EXPECT_EQ(truth[j].tick, fresh_truth[j].tick);
      EXPECT_EQ(truth[j].position, fresh_truth[j].position);
      EXPECT_EQ(truth[j].velocity, fresh_truth[j].velocity);
    }
    compute_coverage(w.scenario().camera, w.terrain(), truth, uavs, coverage);
    const TickCoverage fresh = compute_coverage(w.scenario().camera, w.terrain(), truth, uavs);
    EXPECT_EQ(coverage.seen_by, fresh.seen_by) << "tick " << k;
    EXPECT_EQ(coverage.occluded_for, fresh.occluded_for) << "tick " << k;
    w.camera_frames(k, truth, uavs, coverage, frames);
    expect_same_frames(frames, w.camera_frames(k, truth, uavs, fresh));
  }
}

TEST(WorldSim, TruthUsesTheTerrainHeightUnderTheTarget) {
  // A ramp z = x / 10: target 4 stands at x = 64, so 6.4 m up; the others likewise.
  class Ramp final : public Terrain {
   public:
    double height(const Vec2& xy) const override { return xy.x() / 10.0; }
    bool line_of_sight(const Vec3&, const Vec3&) const override { return true; }
    double max_height() const override { return 10.0; }
    double max_slope_angle() const override { return 0.1; }
  };
  const WorldSim world(camera_scenario(), std::make_shared<Ramp>());
  std::vector<TargetTruth> truth;
  world.truth(12, truth);
  for (const TargetTruth& t : truth) EXPECT_EQ(t.position.z(), t.position.x() / 10.0);
  EXPECT_DOUBLE_EQ(truth_of(truth, 4).position.z(), 6.4);
}

}  // namespace
}  // namespace uavcov
