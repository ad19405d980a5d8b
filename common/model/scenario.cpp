#include "scenario.hpp"

#include <cmath>

namespace uavcov {

// The loader guarantees duration / dt is an integer to within 1e-9 relative, so rounding
// recovers it exactly instead of losing the last tick to a truncation like 499.99999.
Tick Scenario::tick_count() const { return static_cast<Tick>(std::llround(duration / dt)); }

// These are the names written in scenario files; scenario_loader.cpp parses the same strings.
const char* to_string(Algorithm a) {
  switch (a) {
    case Algorithm::single_uav: return "single";
    case Algorithm::gamma_matrix: return "gamma_matrix";
    case Algorithm::voronoi: return "voronoi";
    case Algorithm::coverage_path: return "coverage_path";
    case Algorithm::rollout: return "rollout";
  }
  return "?";
}

const char* to_string(BetaShape s) {
  switch (s) {
    case BetaShape::linear: return "linear";
    case BetaShape::quadratic: return "quadratic";
    case BetaShape::exponential: return "exponential";
  }
  return "?";
}

const char* to_string(PathKind k) {
  switch (k) {
    case PathKind::polyline: return "polyline";
    case PathKind::loop: return "loop";
    case PathKind::back_and_forth: return "back_and_forth";
    case PathKind::circle: return "circle";
  }
  return "?";
}

const char* to_string(MotionKind k) {
  switch (k) {
    case MotionKind::path: return "path";
    case MotionKind::random_walk: return "random_walk";
    case MotionKind::roads: return "roads";
  }
  return "?";
}

const char* to_string(AvoidanceMode m) {
  switch (m) {
    case AvoidanceMode::hold: return "hold";
    case AvoidanceMode::back_away: return "back_away";
  }
  return "?";
}

const char* to_string(TerrainKind k) {
  switch (k) {
    case TerrainKind::flat: return "flat";
    case TerrainKind::procedural: return "procedural";
    case TerrainKind::grid_file: return "grid";
  }
  return "?";
}

}  // namespace uavcov
