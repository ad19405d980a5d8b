#include "kalman_filter.hpp"

#include <Eigen/LU>

#include <algorithm>

namespace uavcov {

KalmanConfig kalman_config(const EstimationSpec& estimation) {
  KalmanConfig c;
  c.position_sigma = std::max(0.01, estimation.position_error / 2.0);
  c.velocity_sigma = std::max(0.01, estimation.speed_error / 2.0);
  return c;
}

Mat4 measurement_noise(const KalmanConfig& config) {
  const double p = config.position_sigma * config.position_sigma;
  const double v = config.velocity_sigma * config.velocity_sigma;
  return Vec4(p, p, v, v).asDiagonal();
}

KalmanEstimate kalman_predict(const KalmanEstimate& estimate, double time, double accel_psd) {
  const double dt = time - estimate.time;
  if (dt <= 0.0) return estimate;
  Mat4 F = Mat4::Identity();
  F(0, 2) = dt;
  F(1, 3) = dt;
  const double q = accel_psd;
  const double pp = q * dt * dt * dt / 3.0;
  const double pv = q * dt * dt / 2.0;
  const double vv = q * dt;
  Mat4 Q = Mat4::Zero();
  Q(0, 0) = Q(1, 1) = pp;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = pv;
  Q(2, 2) = Q(3, 3) = vv;
  KalmanEstimate out;
  out.time = time;
  out.x = F * estimate.x;
  out.P = F * estimate.P * F.transpose() + Q;
  return out;
}

KalmanEstimate kalman_update(const KalmanEstimate& predicted, const Vec4& z, const Mat4& R) {
  const Mat4& P = predicted.P;
  const Mat4 S = P + R;  // H = I
  const Mat4 K = P * S.inverse();
  const Mat4 I_K = Mat4::Identity() - K;
  KalmanEstimate out;
  out.time = predicted.time;
  out.x = predicted.x + K * (z - predicted.x);
  out.P = I_K * P * I_K.transpose() + K * R * K.transpose();
  out.P = 0.5 * (out.P + out.P.transpose());
  return out;
}

}  // namespace uavcov
