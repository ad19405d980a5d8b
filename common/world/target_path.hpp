#pragma once
// Geometry of a target's path, parameterised by an unfolded arc coordinate s (metres travelled
// since the path's start): s grows forever while the target moves, and the path kind decides
// where s lands (wrap for loops and circles, reflect for back-and-forth, stop for polylines).
#include "scenario.hpp"

#include <vector>

namespace uavcov {

class TargetPath {
 public:
  explicit TargetPath(const PathSpec& spec);

  PathKind kind() const { return kind_; }
  // Geometric length of the path, m.
  double length() const { return length_; }
  // Arc length after which the motion repeats: 2 L for back-and-forth, L otherwise
  // (a polyline does not repeat; its period is L, where it stops).
  double period() const;

  Vec2 position(double s) const;
  // Unit direction of motion at s (for back-and-forth, reversed on the way back).
  Vec2 direction(double s) const;
  // Both at once (one fold and one segment search): what a target's truth needs every tick.
  // Equal bit for bit to position(s) and direction(s).
  struct Pose {
    Vec2 position;
    Vec2 direction;
  };
  Pose pose(double s) const;
  // Whether a target at s is still moving (false at the end of a polyline).
  bool moving(double s) const;

  // The arc coordinate in [0, period) of the point of the path nearest to p; among points at the
  // same distance (crossings, and the two ways of a back-and-forth) the one whose direction best
  // matches velocity.
  double project(const Vec2& p, const Vec2& velocity) const;

 private:
  // Position and direction on the folded path, f in [0, L].
  Vec2 position_folded(double f) const;
  Vec2 direction_folded(double f) const;
  // The segment (index of its end vertex) that holds folded coordinate f.
  std::size_t segment_at(double f) const;
  // Maps s to the folded coordinate and the direction sign (+1 forwards, -1 backwards).
  double fold(double s, double* sign) const;

  PathKind kind_;
  std::vector<Vec2> vertices_;      // closed loops repeat the first vertex at the end
  std::vector<double> cumulative_;  // arc length at each vertex
  std::vector<Vec2> directions_;    // unit direction of the segment ending at each vertex
  double length_ = 0.0;
  Vec2 center_ = Vec2::Zero();
  double radius_ = 0.0;
  bool clockwise_ = false;
};

}  // namespace uavcov
