#include "target_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavcov {

namespace {

// std::fmod(x, y) for y > 0, without its division where x is in [0, 2y), which is where a
// mission's arc mostly is: fmod is exact, and there it is x or x - y, which is exact too
// (Sterbenz: y <= x < 2y), so the value is the same bit for bit.
double wrap(double x, double y) {
  if (x >= 0.0 && x < y) return x;
  if (x >= y && x < 2.0 * y) return x - y;
  return std::fmod(x, y);
}

}  // namespace

TargetPath::TargetPath(const PathSpec& spec)
    : kind_(spec.kind), center_(spec.center), radius_(spec.radius), clockwise_(spec.clockwise) {
  if (kind_ == PathKind::circle) {
    if (!(radius_ > 0.0)) throw std::invalid_argument("circle path needs a positive radius");
    length_ = 2.0 * kPi * radius_;
    return;
  }
  if (spec.points.size() < 2) throw std::invalid_argument("path needs at least two points");
  vertices_ = spec.points;
  if (kind_ == PathKind::loop) vertices_.push_back(spec.points.front());
  cumulative_.assign(vertices_.size(), 0.0);
  directions_.assign(vertices_.size(), Vec2::Zero());
  for (std::size_t i = 1; i < vertices_.size(); ++i) {
    const double segment = (vertices_[i] - vertices_[i - 1]).norm();
    if (!(segment > 0.0)) throw std::invalid_argument("path has a zero-length segment");
    cumulative_[i] = cumulative_[i - 1] + segment;
    directions_[i] = (vertices_[i] - vertices_[i - 1]).normalized();
  }
  length_ = cumulative_.back();
}

double TargetPath::period() const {
  return kind_ == PathKind::back_and_forth ? 2.0 * length_ : length_;
}

double TargetPath::fold(double s, double* sign) const {
  *sign = 1.0;
  switch (kind_) {
    case PathKind::polyline:
      return std::clamp(s, 0.0, length_);
    case PathKind::loop:
    case PathKind::circle: {
      double f = wrap(s, length_);
      if (f < 0.0) f += length_;
      return f;
    }
    case PathKind::back_and_forth: {
      double w = wrap(s, 2.0 * length_);
      if (w < 0.0) w += 2.0 * length_;
      if (w <= length_) return w;
      *sign = -1.0;
      return 2.0 * length_ - w;
    }
  }
  return s;
}

Vec2 TargetPath::position_folded(double f) const {
  if (kind_ == PathKind::circle) {
    const double angle = (clockwise_ ? -1.0 : 1.0) * f / radius_;
    return center_ + radius_ * Vec2(std::cos(angle), std::sin(angle));
  }
  const std::size_t i = segment_at(f);
  const double segment = cumulative_[i] - cumulative_[i - 1];
  const double t = std::clamp((f - cumulative_[i - 1]) / segment, 0.0, 1.0);
  return vertices_[i - 1] + t * (vertices_[i] - vertices_[i - 1]);
}

Vec2 TargetPath::direction_folded(double f) const {
  if (kind_ == PathKind::circle) {
    const double angle = (clockwise_ ? -1.0 : 1.0) * f / radius_;
    const Vec2 radial(std::cos(angle), std::sin(angle));
    return clockwise_ ? Vec2(radial.y(), -radial.x()) : Vec2(-radial.y(), radial.x());
  }
  return directions_[segment_at(f)];
}

std::size_t TargetPath::segment_at(double f) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), f);
  return std::min<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin(), 1)),
      cumulative_.size() - 1);
}

Vec2 TargetPath::position(double s) const {
  double sign = 1.0;
  return position_folded(fold(s, &sign));
}

Vec2 TargetPath::direction(double s) const {
  double sign = 1.0;
  const double f = fold(s, &sign);
  return sign * direction_folded(f);
}

TargetPath::Pose TargetPath::pose(double s) const {
  double sign = 1.0;
  const double f = fold(s, &sign);
  if (kind_ == PathKind::circle) return {position_folded(f), sign * direction_folded(f)};
  const std::size_t i = segment_at(f);
  const double segment = cumulative_[i] - cumulative_[i - 1];
  const double t = std::clamp((f - cumulative_[i - 1]) / segment, 0.0, 1.0);
  return {vertices_[i - 1] + t * (vertices_[i] - vertices_[i - 1]), sign * directions_[i]};
}

bool TargetPath::moving(double s) const { return kind_ != PathKind::polyline || s < length_; }

double TargetPath::project(const Vec2& p, const Vec2& velocity) const {
  // Every candidate point, in a fixed order, as (distance to p, arc): enumerated twice below
  // rather than stored, so that a projection (every measurement a UAV merges) allocates nothing.
  const auto each_candidate = [&](auto&& visit) {
    if (kind_ == PathKind::circle) {
      const Vec2 r = p - center_;
      double angle = r.squaredNorm() > 0.0 ? std::atan2(r.y(), r.x()) : 0.0;
      if (clockwise_) angle = -angle;
      if (angle < 0.0) angle += 2.0 * kPi;
      visit(std::abs(r.norm() - radius_), angle * radius_);
      return;
    }
    for (std::size_t i = 1; i < vertices_.size(); ++i) {
      const Vec2 a = vertices_[i - 1];
      const Vec2 ab = vertices_[i] - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double f = cumulative_[i - 1] + t * (cumulative_[i] - cumulative_[i - 1]);
      const double d = (a + t * ab - p).norm();
      visit(d, f);
      if (kind_ == PathKind::back_and_forth) visit(d, 2.0 * length_ - f);
    }
  };
  double best_distance = std::numeric_limits<double>::infinity();
  each_candidate([&](double d, double) { best_distance = std::min(best_distance, d); });
  // Candidates as near as the nearest (within a millimetre) are told apart by the direction of
  // motion; the first of equals wins, which keeps the choice deterministic.
  const double tolerance = 1e-3;
  double best_s = 0.0;
  double best_alignment = -std::numeric_limits<double>::infinity();
  each_candidate([&](double d, double s) {
    if (d > best_distance + tolerance) return;
    const double alignment = velocity.squaredNorm() > 0.0 ? direction(s).dot(velocity) : 0.0;
    if (alignment > best_alignment + 1e-12) {
      best_alignment = alignment;
      best_s = s;
    }
  });
  return best_s;
}

}  // namespace uavcov
