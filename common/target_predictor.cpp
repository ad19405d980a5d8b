#include "target_predictor.hpp"

#include <algorithm>

namespace uavcov {

PathPredictor::PathPredictor(std::shared_ptr<const TargetPath> path) : path_(std::move(path)) {}

void PathPredictor::update(const Observation& measurement) {
  time_ = measurement.time;
  arc_ = path_->project(measurement.position, measurement.velocity);
  // Only the speed along the path is meaningful; a measurement error can make it point
  // backwards when the target is slow, but targets do not reverse on their paths.
  speed_ = std::max(0.0, measurement.velocity.dot(path_->direction(arc_)));
}

Vec2 PathPredictor::predict(double time) const {
  return path_->position(arc_ + speed_ * (time - time_));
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

}  // namespace uavcov
