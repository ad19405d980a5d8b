#include "target_predictor.hpp"

#include <algorithm>

namespace uavcov {

PathPredictor::PathPredictor(std::shared_ptr<const TargetPath> path) : path_(std::move(path)) {}

void PathPredictor::update(const Observation& measurement) {
  latest_ = measurement;
  settled_ = false;
}

void PathPredictor::settle() const {
  if (settled_) return;
  arc_ = path_->project(latest_.position, latest_.velocity);
  // Only the speed along the path is meaningful; a measurement error can make it point
  // backwards when the target is slow, but targets do not reverse on their paths.
  speed_ = std::max(0.0, latest_.velocity.dot(path_->direction(arc_)));
  settled_ = true;
}

Vec2 PathPredictor::predict(double time) const {
  settle();
  return path_->position(arc_ + speed_ * (time - latest_.time));
}

std::unique_ptr<TargetPredictor> PathPredictor::clone() const {
  return std::make_unique<PathPredictor>(*this);
}

DeadReckoningPredictor::DeadReckoningPredictor(const RegionSpec& region) : region_(region) {}

void DeadReckoningPredictor::update(const Observation& measurement) { last_ = measurement; }

Vec2 DeadReckoningPredictor::predict(double time) const {
  const Vec2 p = last_.position + last_.velocity * (time - last_.time);
  return {std::clamp(p.x(), 0.0, region_.width), std::clamp(p.y(), 0.0, region_.height)};
}

std::unique_ptr<TargetPredictor> DeadReckoningPredictor::clone() const {
  return std::make_unique<DeadReckoningPredictor>(*this);
}

KalmanPredictor::KalmanPredictor(const RegionSpec& region, const KalmanConfig& config,
                                 double reorder_window)
    : region_(region), config_(config), R_(measurement_noise(config)), window_(reorder_window) {}

void KalmanPredictor::observe(const Observation& m, UavId observer, bool /*freshest*/) {
  if (has_anchor_ && m.time <= anchor_.time) return;  // too late to be fused in order
  const auto before = [](const Step& s, double time, UavId who) {
    return s.posterior.time < time || (s.posterior.time == time && s.observer < who);
  };
  auto it = std::lower_bound(steps_.begin(), steps_.end(), m.time,
                             [&](const Step& s, double time) { return before(s, time, observer); });
  if (it != steps_.end() && it->posterior.time == m.time && it->observer == observer) return;
  Step step;
  step.observer = observer;
  step.z << m.position, m.velocity;
  step.posterior.time = m.time;
  const auto index = static_cast<std::size_t>(it - steps_.begin());
  steps_.insert(it, step);
  rerun_from(index);
  // Fold what no late measurement can precede any more into the anchor.
  while (steps_.size() > 1 && steps_.front().posterior.time < steps_.back().posterior.time - window_) {
    anchor_ = steps_.front().posterior;
    has_anchor_ = true;
    steps_.erase(steps_.begin());
  }
}

void KalmanPredictor::rerun_from(std::size_t index) {
  for (std::size_t i = index; i < steps_.size(); ++i) {
    Step& s = steps_[i];
    const double time = s.posterior.time;
    if (i == 0 && !has_anchor_) {
      // The first measurement initialises the filter: the state is what was measured, with
      // the measurement's own covariance.
      s.posterior.x = s.z;
      s.posterior.P = R_;
      continue;
    }
    const KalmanEstimate& prior = i == 0 ? anchor_ : steps_[i - 1].posterior;
    s.posterior = kalman_update(kalman_predict(prior, time, config_.accel_psd), s.z, R_);
  }
}

const KalmanEstimate& KalmanPredictor::estimate() const {
  return steps_.empty() ? anchor_ : steps_.back().posterior;
}

KalmanEstimate KalmanPredictor::estimate_at(double time) const {
  return kalman_predict(estimate(), time, config_.accel_psd);
}

Vec2 KalmanPredictor::predict(double time) const {
  const KalmanEstimate& e = estimate();
  const double dt = std::max(0.0, time - e.time);
  const Vec2 p = e.x.head<2>() + e.x.tail<2>() * dt;
  return {std::clamp(p.x(), 0.0, region_.width), std::clamp(p.y(), 0.0, region_.height)};
}

double KalmanPredictor::speed_bound() const { return estimate().x.tail<2>().norm(); }

Mat2 KalmanPredictor::position_covariance(double time) const {
  return estimate_at(time).P.topLeftCorner<2, 2>();
}

std::unique_ptr<TargetPredictor> KalmanPredictor::clone() const {
  return std::make_unique<KalmanPredictor>(*this);
}

}  // namespace uavcov
