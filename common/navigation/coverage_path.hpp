#pragma once
// The complete-coverage-path baseline of the paper's figure 7: a boustrophedon (lawn-mower)
// path over the region, flown with the same guidance law and limits as the other algorithms.
#include "scenario.hpp"

#include <vector>

namespace uavcov {

struct Rect {
  double x0, y0, x1, y1;
};

// Waypoints of a boustrophedon over `area`: lanes parallel to x, `lane_spacing` apart, the first
// and last `margin` inside the edges (the last lane is moved in so that it stays inside).
std::vector<Vec2> boustrophedon(const Rect& area, double lane_spacing, double margin);

// The strip of the region UAV number `index` (0-based) of `count` sweeps: horizontal bands.
Rect coverage_strip(const RegionSpec& region, int index, int count);

// Follows the waypoints forwards, then backwards, forever.
class CoveragePathFollower {
 public:
  CoveragePathFollower(std::vector<Vec2> waypoints, double arrive_radius);
  // The waypoint to steer to from `position`, advancing past any reached.
  Vec2 target(const Vec2& position);
  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  std::size_t next_index() const { return index_; }

 private:
  std::vector<Vec2> waypoints_;
  double arrive_radius_;
  std::size_t index_ = 0;
  int direction_ = 1;
};

}  // namespace uavcov
