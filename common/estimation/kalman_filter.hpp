#pragma once
// A constant-velocity Kalman filter for one ground target, state [x y vx vy], used when the
// targets' paths are unknown. The camera measures position and velocity, so H = I.
#include "scenario.hpp"
#include "types.hpp"

#include <Eigen/Core>

namespace uavcov {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Mat2 = Eigen::Matrix2d;

struct KalmanConfig {
  // Spectral density of the white acceleration driving the model, m^2/s^3 per axis. 0.005
  // lets a 0.2 m/s target's velocity drift by sqrt(0.005 * 10) = 0.22 m/s in 10 s: a turn.
  double accel_psd = 0.005;
  double position_sigma = 0.01;  // m, one axis
  double velocity_sigma = 0.01;  // m/s, one axis
};

// Measurement noise from the scenario's error bounds: the world draws the error uniform in a
// disc of radius e, whose variance per axis is e^2 / 4, so sigma = e / 2. A floor of 1 cm
// (1 cm/s) keeps the innovation covariance invertible when the scenario says "no error".
KalmanConfig kalman_config(const EstimationSpec& estimation);

struct KalmanEstimate {
  double time = 0.0;  // s
  Vec4 x = Vec4::Zero();
  Mat4 P = Mat4::Identity();
};

// Moves the estimate to `time` (>= estimate.time): x <- F x, P <- F P F' + Q, with, per axis,
// Q = q [[dt^3/3, dt^2/2], [dt^2/2, dt]] (the continuous white-acceleration model).
KalmanEstimate kalman_predict(const KalmanEstimate& estimate, double time, double accel_psd);

// Folds in a measurement z = [x y vx vy] with noise R, Joseph form (stays symmetric and
// positive semi-definite whatever the rounding).
KalmanEstimate kalman_update(const KalmanEstimate& predicted, const Vec4& z, const Mat4& R);

Mat4 measurement_noise(const KalmanConfig& config);

}  // namespace uavcov
