// Prediction of a target out of view from its last measurement.
#include "target_predictor.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace uavcov {
namespace {

std::shared_ptr<const TargetPath> square_loop() {
  PathSpec s;
  s.kind = PathKind::loop;
  s.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(10.0, 10.0), Vec2(0.0, 10.0)};
  return std::make_shared<TargetPath>(s);
}

void expect_point(const Vec2& actual, double x, double y, double tol = 1e-12) {
  EXPECT_NEAR(actual.x(), x, tol);
  EXPECT_NEAR(actual.y(), y, tol);
}

TEST(PathPredictor, PredictsAlongTheKnownPath) {
  // GIVEN a square loop (L = 40) and a measurement at t = 2 of (5, 0.1) moving (0.5, 0.05):
  //       the path point is s = 5, the speed along the path (0.5, 0.05).(1, 0) = 0.5
  // THEN at t = 22 the target is 10 m further, s = 15: (10, 5), round the corner, not
  //      dead-reckoned to (15, 1.1); at t = 82, 40 m further: back at (5, 0).
  PathPredictor p(square_loop());
  p.update({1, 2.0, Vec2(5.0, 0.1), Vec2(0.5, 0.05)});
  EXPECT_NEAR(p.measured_arc(), 5.0, 1e-12);
  EXPECT_NEAR(p.measured_speed(), 0.5, 1e-12);
  expect_point(p.predict(2.0), 5.0, 0.0);
  expect_point(p.predict(12.0), 10.0, 0.0);
  expect_point(p.predict(22.0), 10.0, 5.0);
  expect_point(p.predict(42.0), 5.0, 10.0);
  expect_point(p.predict(82.0), 5.0, 0.0);
}

TEST(PathPredictor, ANewMeasurementReplacesTheOld) {
  PathPredictor p(square_loop());
  p.update({1, 0.0, Vec2(0.0, 0.0), Vec2(1.0, 0.0)});
  // Measured again at t = 10 at (0, 5) on the closing side, moving (0, -0.25): s = 35.
  p.update({1, 10.0, Vec2(0.0, 5.0), Vec2(0.0, -0.25)});
  EXPECT_NEAR(p.measured_arc(), 35.0, 1e-12);
  // 20 s at 0.25 m/s = 5 m: s = 40, the start corner.
  expect_point(p.predict(30.0), 0.0, 0.0);
  // 40 s: s = 45, (5, 0).
  expect_point(p.predict(50.0), 5.0, 0.0);
}

TEST(PathPredictor, ReadAfterEveryMeasurementOrOnlyAtTheEndPredictsTheSame) {
  // The projection waits until a prediction is read: a predictor read after each of several
  // measurements, one read only after the last and a copy made before any read agree exactly.
  const std::vector<Observation> measurements = {{1, 0.0, Vec2(0.0, 0.0), Vec2(1.0, 0.0)},
                                                 {1, 10.0, Vec2(0.0, 5.0), Vec2(0.0, -0.25)},
                                                 {1, 12.0, Vec2(9.8, 3.0), Vec2(0.1, 0.4)}};
  PathPredictor every(square_loop());
  PathPredictor last(square_loop());
  for (const Observation& m : measurements) {
    every.update(m);
    (void)every.predict(m.time + 1.0);
    last.update(m);
  }
  const std::unique_ptr<TargetPredictor> copy = last.clone();
  for (const double t : {12.0, 20.0, 57.5}) {
    EXPECT_EQ(last.predict(t), every.predict(t));
    EXPECT_EQ(copy->predict(t), every.predict(t));
  }
  EXPECT_EQ(last.measured_arc(), every.measured_arc());
  EXPECT_EQ(last.speed_bound(), every.speed_bound());
  // (9.8, 3) lies on the side x = 10 at s = 13, moving (0.1, 0.4): 0.4 m/s along it.
  EXPECT_NEAR(last.measured_arc(), 13.0, 1e-12);
  EXPECT_NEAR(last.speed_bound(), 0.4, 1e-12);
}

TEST(PathPredictor, BackwardsMeasuredSpeedIsNotFollowed) {
  // On (5, 0) the path goes +x; a measured (-0.05, 0) is error, not reversal: speed 0.
  PathPredictor p(square_loop());
  p.update({1, 0.0, Vec2(5.0, 0.0), Vec2(-0.05, 0.0)});
  EXPECT_EQ(p.measured_speed(), 0.0);
  expect_point(p.predict(100.0), 5.0, 0.0);
}

TEST(PathPredictor, BackAndForthFromAMeasurementOnTheWayBack) {
  // (0, 0) -> (10, 0) back and forth (L = 10). At t = 0, (6, 0) moving (-1, 0): the way back,
  // s = 20 - 6 = 14. At t = 3 it is at (3, 0); it reaches (0, 0) at t = 6 and at t = 8 it is
  // at (2, 0) going out again.
  PathSpec s;
  s.kind = PathKind::back_and_forth;
  s.points = {Vec2(0.0, 0.0), Vec2(10.0, 0.0)};
  PathPredictor p(std::make_shared<TargetPath>(s));
  p.update({1, 0.0, Vec2(6.0, 0.0), Vec2(-1.0, 0.0)});
  EXPECT_NEAR(p.measured_arc(), 14.0, 1e-12);
  EXPECT_NEAR(p.measured_speed(), 1.0, 1e-12);
  expect_point(p.predict(3.0), 3.0, 0.0);
  expect_point(p.predict(8.0), 2.0, 0.0);
}

TEST(PathPredictor, CloneIsIndependent) {
  PathPredictor p(square_loop());
  p.update({1, 0.0, Vec2(5.0, 0.0), Vec2(1.0, 0.0)});
  const std::unique_ptr<TargetPredictor> copy = p.clone();
  p.update({1, 0.0, Vec2(10.0, 5.0), Vec2(0.0, 1.0)});
  expect_point(copy->predict(1.0), 6.0, 0.0);
  expect_point(p.predict(1.0), 10.0, 6.0);
}

TEST(DeadReckoningPredictor, StraightLineKeptInsideTheRegion) {
  RegionSpec region;
  region.width = 100.0;
  region.height = 80.0;
  DeadReckoningPredictor p(region);
  // From (95, 50) at t = 1 moving (1, 0.5): t = 4 gives (98, 51.5); t = 21 would be (115, 60),
  // clamped to x = 100.
  p.update({1, 1.0, Vec2(95.0, 50.0), Vec2(1.0, 0.5)});
  expect_point(p.predict(4.0), 98.0, 51.5);
  expect_point(p.predict(21.0), 100.0, 60.0);
  // Far enough and y leaves too: t = 101 -> (195, 100) -> (100, 80).
  expect_point(p.predict(101.0), 100.0, 80.0);
}

TEST(PredictorSpeedBound, IsTheSpeedThePredictionMovesAt) {
  // GIVEN the square loop measured at (5, 0.1) moving (0.5, 0.05): 0.5 m/s along the path
  // THEN the bound is 0.5, and over any second the prediction moves at most 0.5 m (round the
  //      corner at (10, 0) it moves less, cutting it).
  PathPredictor path(square_loop());
  path.update({1, 2.0, Vec2(5.0, 0.1), Vec2(0.5, 0.05)});
  EXPECT_NEAR(path.speed_bound(), 0.5, 1e-12);
  for (double t = 2.0; t < 100.0; t += 1.0) {
    EXPECT_LE((path.predict(t + 1.0) - path.predict(t)).norm(), path.speed_bound() + 1e-12);
  }
  // GIVEN dead reckoning from (95, 50) moving (3, 4): 5 m/s, then held at the edge x = 100
  RegionSpec region;
  DeadReckoningPredictor straight(region);
  straight.update({1, 0.0, Vec2(95.0, 50.0), Vec2(3.0, 4.0)});
  EXPECT_NEAR(straight.speed_bound(), 5.0, 1e-12);
  EXPECT_LE((straight.predict(3.0) - straight.predict(1.0)).norm(), 2.0 * 5.0 + 1e-12);
  // GIVEN a Kalman filter from one measurement moving (0.3, -0.4): 0.5 m/s
  KalmanPredictor filter(region, KalmanConfig{});
  filter.update({1, 0.0, Vec2(50.0, 50.0), Vec2(0.3, -0.4)});
  EXPECT_NEAR(filter.speed_bound(), 0.5, 1e-12);
  expect_point(filter.predict(10.0), 53.0, 46.0, 1e-9);
}

}  // namespace
}  // namespace uavcov
