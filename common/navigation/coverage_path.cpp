#include "coverage_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavcov {

std::vector<Vec2> boustrophedon(const Rect& area, double lane_spacing, double margin) {
  if (!(lane_spacing > 0.0)) throw std::invalid_argument("lane spacing must be positive");
  const double x_left = std::min(area.x0 + margin, (area.x0 + area.x1) / 2.0);
  const double x_right = std::max(area.x1 - margin, (area.x0 + area.x1) / 2.0);
  const double y_first = std::min(area.y0 + margin, (area.y0 + area.y1) / 2.0);
  const double y_last = std::max(area.y1 - margin, y_first);
  std::vector<double> lanes;
  for (double y = y_first; y < y_last - 1e-9; y += lane_spacing) lanes.push_back(y);
  lanes.push_back(y_last);
  std::vector<Vec2> waypoints;
  bool left_to_right = true;
  for (double y : lanes) {
    const double from = left_to_right ? x_left : x_right;
    const double to = left_to_right ? x_right : x_left;
    waypoints.emplace_back(from, y);
    if (to != from) waypoints.emplace_back(to, y);
    left_to_right = !left_to_right;
  }
  return waypoints;
}

Rect coverage_strip(const RegionSpec& region, int index, int count) {
  const double band = region.height / std::max(count, 1);
  return {0.0, band * index, region.width, band * (index + 1)};
}

CoveragePathFollower::CoveragePathFollower(std::vector<Vec2> waypoints, double arrive_radius)
    : waypoints_(std::move(waypoints)), arrive_radius_(arrive_radius) {
  if (waypoints_.empty()) throw std::invalid_argument("coverage path needs waypoints");
}

Vec2 CoveragePathFollower::target(const Vec2& position) {
  // Bounded: at most one pass over the waypoints per call.
  for (std::size_t guard = 0; guard < waypoints_.size(); ++guard) {
    if ((waypoints_[index_] - position).norm() > arrive_radius_) break;
    if (waypoints_.size() == 1) break;
    if ((direction_ > 0 && index_ + 1 == waypoints_.size()) || (direction_ < 0 && index_ == 0)) {
      direction_ = -direction_;
    }
    index_ = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(index_) + direction_);
  }
  return waypoints_[index_];
}

}  // namespace uavcov
