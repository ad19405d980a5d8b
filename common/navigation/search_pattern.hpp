#pragma once
// The search for a lost target (the paper's future work, section 6): an expanding square around
// the prediction, stretched along the major axis of the prediction's covariance, flown with the
// same guidance law as a pursuit.
#include "kalman_filter.hpp"
#include "scenario.hpp"
#include "types.hpp"

#include <vector>

namespace uavcov {

struct SearchPattern {
  std::vector<Vec2> waypoints;  // the prediction first
  double spacing = 0.0;         // m between neighbouring legs
  Vec2 major_axis{1.0, 0.0};    // unit, the first leg's axis (the covariance's major axis)
  int seed_half_cells = 0;      // half-length of the first leg along the major axis, in legs
};

// The lane spacing of a search: R sqrt(2), the side of the square inscribed in the footprint.
// The camera sweeps a band 2R wide along long lanes, but the short legs at the centre of an
// expanding square leave the corners of its cells to a single pass, which sees all of a cell
// only when the cell's half-diagonal is at most R.
double search_spacing(double footprint_radius);

// An expanding square in the frame of the covariance's principal axes (u major, v minor),
// centred on `center`: it starts with a leg of 2 a0 + 1 cells along u, where
// a0 = floor(2 (sigma_major - sigma_minor) / spacing) (the excess of the 2-sigma ellipse along
// its major axis), then legs of m cells along v and 2 a0 + m along u, m = 1, 2, ..., turning
// the same way, so that each ring lies one spacing outside the last. It ends with the first ring
// whose lanes cover the whole region. Waypoints are clamped to the region shrunk by half a spacing
// (the footprint still covers the edge), and consecutive repeats are dropped.
// @pre footprint_radius > 0.
// `heading` is the searching UAV's: the swath it flew to get here was just seen empty, so the
// pattern first goes on ahead: to the end of the stretched leg that lies ahead (a0 >= 1, u
// chosen with u . heading <= 0), or, when the covariance is about round (a0 = 0), with u the
// heading itself.
SearchPattern expanding_search(const Vec2& center, const Mat2& covariance,
                               double footprint_radius, const RegionSpec& region,
                               const Vec2& heading = Vec2(1.0, 0.0));

// Flies a search pattern once, waypoint after waypoint.
class SearchFollower {
 public:
  // A waypoint is reached within `arrive_radius`, or, when `turn_radius` > 0, within
  // `pass_radius` while it lies inside one of the two turning circles tangent to the heading:
  // the guidance law cannot fly onto such a point without a loop, and with the point abeam it
  // reverses every tick and stays there (a UAV once stood 260 s beside a clamped corner).
  SearchFollower(SearchPattern pattern, double arrive_radius, double turn_radius = 0.0,
                 double pass_radius = 0.0);
  // The waypoint to steer to from `position` flying along `heading` (unit), advancing past any
  // reached.
  Vec2 target(const Vec2& position, const Vec2& heading = Vec2::Zero());
  bool finished() const { return index_ >= pattern_.waypoints.size(); }
  const SearchPattern& pattern() const { return pattern_; }
  std::size_t next_index() const { return index_; }

 private:
  SearchPattern pattern_;
  double arrive_radius_;
  double turn_radius_;
  double pass_radius_;
  std::size_t index_ = 0;
};

}  // namespace uavcov
