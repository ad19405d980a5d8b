// The constant-velocity Kalman filter for targets on unknown paths, and the predictor that feeds
// it measurements arriving late, duplicated and out of order.
#include "kalman_filter.hpp"
#include "target_predictor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace uavcov {
namespace {

TEST(KalmanFilter, OnePredictAndOneUpdateMatchTheHandComputation) {
  // GIVEN at t = 0: x = [0 0 1 0] (at the origin, 1 m/s along x), P = I; q = 3 m^2/s^3;
  //       R = I (sigma 1 m and 1 m/s).
  // Predict to t = 1 (per axis, state [p v]):
  //   x = [1 0 1 0];  F P F' = [[1+1, 1], [1, 1]] = [[2, 1], [1, 1]];
  //   Q = 3 [[1/3, 1/2], [1/2, 1]] = [[1, 1.5], [1.5, 3]];  P = [[3, 2.5], [2.5, 4]].
  // Update with z = [2 0 1 0] (innovation along x: [1, 0]):
  //   S = P + R = [[4, 2.5], [2.5, 5]], det S = 20 - 6.25 = 13.75 = 55/4,
  //   S^-1 = (4/55) [[5, -2.5], [-2.5, 4]],
  //   K = P S^-1 = (4/55) [[15 - 6.25, -7.5 + 10], [12.5 - 10, -6.25 + 16]]
  //              = (4/55) [[8.75, 2.5], [2.5, 9.75]] = [[7/11, 2/11], [2/11, 39/55]];
  //   x = [1 + 7/11, 0, 1 + 2/11, 0];
  //   P+ = (I - K) P = [[4/11 * 3 - 2/11 * 2.5, 4/11 * 2.5 - 2/11 * 4],
  //                     [-2/11 * 3 + 16/55 * 2.5, -2/11 * 2.5 + 16/55 * 4]]
  //      = [[7/11, 2/11], [2/11, 39/55]]  (= K, as it must with R = I).
  // The y axis sees the same covariance and a zero innovation.
  KalmanEstimate e;
  e.time = 0.0;
  e.x << 0.0, 0.0, 1.0, 0.0;
  e.P = Mat4::Identity();
  const KalmanEstimate predicted = kalman_predict(e, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(predicted.time, 1.0);
  EXPECT_DOUBLE_EQ(predicted.x(0), 1.0);
  EXPECT_DOUBLE_EQ(predicted.P(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(predicted.P(0, 2), 2.5);
  EXPECT_DOUBLE_EQ(predicted.P(2, 2), 4.0);
  EXPECT_DOUBLE_EQ(predicted.P(1, 1), 3.0);
  EXPECT_DOUBLE_EQ(predicted.P(0, 1), 0.0);

  const KalmanEstimate updated = kalman_update(predicted, Vec4(2.0, 0.0, 1.0, 0.0), Mat4::Identity());
  const double tol = 1e-12;
  EXPECT_NEAR(updated.x(0), 1.0 + 7.0 / 11.0, tol);
  EXPECT_NEAR(updated.x(1), 0.0, tol);
  EXPECT_NEAR(updated.x(2), 1.0 + 2.0 / 11.0, tol);
  EXPECT_NEAR(updated.x(3), 0.0, tol);
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(updated.P(axis, axis), 7.0 / 11.0, tol);
    EXPECT_NEAR(updated.P(axis, axis + 2), 2.0 / 11.0, tol);
    EXPECT_NEAR(updated.P(axis + 2, axis), 2.0 / 11.0, tol);
    EXPECT_NEAR(updated.P(axis + 2, axis + 2), 39.0 / 55.0, tol);
  }
  EXPECT_NEAR(updated.P(0, 1), 0.0, tol);
  EXPECT_NEAR(updated.P(0, 3), 0.0, tol);
}

TEST(KalmanFilter, MeasurementNoiseComesFromTheScenarioErrorBounds) {
  // An error uniform in a disc of radius e has variance e^2 / 4 per axis: sigma = e / 2.
  EstimationSpec e;
  e.position_error = 2.0;
  e.speed_error = 0.0;  // "no error": the floor of 1 cm/s
  const KalmanConfig c = kalman_config(e);
  EXPECT_DOUBLE_EQ(c.position_sigma, 1.0);
  EXPECT_DOUBLE_EQ(c.velocity_sigma, 0.01);
  EXPECT_DOUBLE_EQ(c.accel_psd, 0.005);
  const Mat4 R = measurement_noise(c);
  EXPECT_DOUBLE_EQ(R(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(R(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(R(2, 2), 1e-4);
  EXPECT_DOUBLE_EQ(R(0, 2), 0.0);
}

KalmanConfig half_metre_config() {
  KalmanConfig c;
  c.accel_psd = 0.005;
  c.position_sigma = 0.5;
  c.velocity_sigma = 0.5;
  return c;
}

TEST(KalmanPredictor, CovarianceGrowsOutOfView) {
  // GIVEN one measurement at t = 0 (P = R: 0.25 m^2 and 0.25 m^2/s^2, no cross term)
  // THEN out of view the position variance is 0.25 + 0.25 t^2 + q t^3 / 3: at t = 10,
  //      0.25 + 25 + 0.005 * 1000 / 3 = 26.91666...; and it only grows.
  const RegionSpec region{100.0, 100.0};
  KalmanPredictor p(region, half_metre_config());
  p.observe({1, 0.0, Vec2(50.0, 50.0), Vec2(0.2, 0.0)}, 1, true);
  EXPECT_NEAR(p.position_covariance(10.0)(0, 0), 0.25 + 25.0 + 5.0 / 3.0, 1e-9);
  EXPECT_NEAR(p.position_covariance(10.0)(1, 1), 0.25 + 25.0 + 5.0 / 3.0, 1e-9);
  double previous = 0.0;
  for (double t = 0.0; t <= 200.0; t += 5.0) {
    const double var = p.position_covariance(t)(0, 0);
    EXPECT_GT(var, previous);
    previous = var;
  }
  // The prediction is dead reckoning of the estimate, kept inside the region.
  EXPECT_NEAR(p.predict(10.0).x(), 52.0, 1e-12);
  EXPECT_NEAR(p.predict(1000.0).x(), 100.0, 1e-12);
}

std::vector<std::pair<Observation, UavId>> track() {
  // A target moving at (0.3, -0.1) m/s, measured every 0.1 s by UAV 1 and from t = 0.5 also by
  // UAV 2, with small made-up errors.
  std::vector<std::pair<Observation, UavId>> out;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    const double e = 0.02 * ((k * 7) % 5 - 2);
    out.push_back({{1, t, Vec2(10.0 + 0.3 * t + e, 20.0 - 0.1 * t - e), Vec2(0.3 - e, -0.1 + e)}, 1});
    if (k >= 5) {
      out.push_back({{1, t, Vec2(10.0 + 0.3 * t - e, 20.0 - 0.1 * t + e), Vec2(0.3 + e, -0.1)}, 2});
    }
  }
  return out;
}

void expect_same(const KalmanEstimate& a, const KalmanEstimate& b) {
  EXPECT_EQ(a.time, b.time);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.x(i), b.x(i)) << i;
    for (int j = 0; j < 4; ++j) EXPECT_EQ(a.P(i, j), b.P(i, j)) << i << "," << j;
  }
}

TEST(KalmanPredictor, OrderAndDuplicatesOfMeasurementsDoNotChangeTheEstimate) {
  const RegionSpec region{100.0, 100.0};
  const auto all = track();
  // In (time, observer) order, as a UAV that heard everything at once would fuse them.
  KalmanPredictor in_order(region, half_metre_config());
  for (const auto& [o, who] : all) in_order.observe(o, who, true);

  // The way teammates hear them: UAV 2's own at once, UAV 1's one tick later; plus snapshot
  // repeats of what already arrived.
  KalmanPredictor late(region, half_metre_config());
  std::vector<std::pair<Observation, UavId>> delayed;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& [o, who] = all[i];
    if (who == 2) late.observe(o, who, true);
    else delayed.push_back(all[i]);
    // Deliver UAV 1's measurements older than this one's time.
    while (!delayed.empty() && delayed.front().first.time < o.time - 0.05) {
      late.observe(delayed.front().first, delayed.front().second, false);
      late.observe(delayed.front().first, delayed.front().second, false);  // a snapshot repeat
      delayed.erase(delayed.begin());
    }
  }
  for (const auto& [o, who] : delayed) late.observe(o, who, false);
  expect_same(in_order.estimate(), late.estimate());

  // And against the plain chain of predict + update in (time, observer) order.
  const Mat4 R = measurement_noise(half_metre_config());
  auto sorted = all;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.first.time < b.first.time || (a.first.time == b.first.time && a.second < b.second);
  });
  KalmanEstimate chain;
  chain.time = sorted.front().first.time;
  chain.x << sorted.front().first.position, sorted.front().first.velocity;
  chain.P = R;
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    Vec4 z;
    z << sorted[i].first.position, sorted[i].first.velocity;
    chain = kalman_update(kalman_predict(chain, sorted[i].first.time, 0.005), z, R);
  }
  expect_same(chain, in_order.estimate());
}

TEST(KalmanPredictor, AMeasurementOlderThanTheWindowIsIgnored) {
  const RegionSpec region{100.0, 100.0};
  KalmanPredictor p(region, half_metre_config(), /*reorder_window=*/1.0);
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    p.observe({1, t, Vec2(10.0 + 0.2 * t, 10.0), Vec2(0.2, 0.0)}, 1, true);
  }
  EXPECT_LE(p.pending(), 11u);  // 1 s of 0.1 s steps, plus the newest
  const KalmanEstimate before = p.estimate();
  // From t = 0.5, long folded into the anchor: fusing it now would break the time order.
  p.observe({1, 0.5, Vec2(90.0, 90.0), Vec2(0.0, 0.0)}, 2, false);
  expect_same(before, p.estimate());
}

TEST(KalmanPredictor, ConvergesToTheTrueVelocityOfAStraightTrack) {
  const RegionSpec region{100.0, 100.0};
  KalmanPredictor p(region, half_metre_config());
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.1 * k;
    const double e = 0.3 * ((k * 13) % 7 - 3) / 3.0;  // bounded, zero-mean-ish error
    p.observe({1, t, Vec2(10.0 + 0.25 * t + e, 30.0 + 0.1 * t - e), Vec2(0.25 + e, 0.1 - e)}, 1,
              true);
  }
  EXPECT_NEAR(p.estimate().x(2), 0.25, 0.05);
  EXPECT_NEAR(p.estimate().x(3), 0.1, 0.05);
  // Many measurements shrink the position variance below the measurement's own 0.25 m^2.
  EXPECT_LT(p.estimate().P(0, 0), 0.25);
}

}  // namespace
}  // namespace uavcov
