#include "grid_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace uavcov {

namespace {

// How far below the surface a ray may dip and still count as clear, m. The target end of a
// camera ray lies on the surface itself, where rounding leaves h - z at about 1e-14 m; a real
// obstacle blocks by far more than a micrometre.
constexpr double kClearance = 1e-6;

// The bilinear patch of one cell, h = h00 + a u + b v + c u v with local u, v in [0, 1].
struct Patch {
  double h00, a, b, c;
  double top;  // highest corner: the patch never exceeds it
};

}  // namespace

GridTerrain::GridTerrain(int columns, int rows, const Vec2& origin, double cell,
                         std::vector<float> heights)
    : columns_(columns), rows_(rows), origin_(origin), cell_(cell), heights_(std::move(heights)) {
  if (columns_ < 2 || rows_ < 2) {
    throw std::invalid_argument("a height grid needs at least 2 x 2 nodes, got " +
                                std::to_string(columns_) + " x " + std::to_string(rows_));
  }
  const auto nodes = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  if (nodes > kMaxGridNodes) {
    throw std::invalid_argument("a height grid of " + std::to_string(columns_) + " x " +
                                std::to_string(rows_) + " nodes is more than the " +
                                std::to_string(kMaxGridNodes) +
                                " the terrain topic carries; use a coarser resolution");
  }
  if (heights_.size() != nodes) {
    throw std::invalid_argument("a height grid of " + std::to_string(columns_) + " x " +
                                std::to_string(rows_) + " nodes needs " + std::to_string(nodes) +
                                " heights, got " + std::to_string(heights_.size()));
  }
  if (!(std::isfinite(cell_) && cell_ > 0.0)) {
    throw std::invalid_argument("the cell size of a height grid must be positive and finite");
  }
  if (!std::isfinite(origin_.x()) || !std::isfinite(origin_.y())) {
    throw std::invalid_argument("the origin of a height grid must be finite");
  }
  max_height_ = -std::numeric_limits<double>::infinity();
  for (float h : heights_) {
    if (!std::isfinite(h)) throw std::invalid_argument("a height grid holds a non-finite height");
    max_height_ = std::max(max_height_, static_cast<double>(h));
  }
  // alpha_0 of (22): the steepest slope of the surface. In a cell the gradient of the bilinear
  // patch is ((a + c v), (b + c u)) / cell, affine in (u, v); its norm is convex, so its largest
  // value over the cell is at one of the four corners. The max over every cell and corner is the
  // exact steepest slope of the whole surface (the clamped outside has no steeper slope: its
  // gradient is one component of an edge cell's).
  double steepest = 0.0;
  for (int j = 0; j + 1 < rows_; ++j) {
    for (int i = 0; i + 1 < columns_; ++i) {
      const double h00 = at(i, j), h10 = at(i + 1, j), h01 = at(i, j + 1), h11 = at(i + 1, j + 1);
      const double a = h10 - h00, b = h01 - h00, c = h00 - h10 - h01 + h11;
      for (int corner = 0; corner < 4; ++corner) {
        const double u = corner & 1, v = corner >> 1;
        steepest = std::max(steepest, std::hypot(a + c * v, b + c * u));
      }
    }
  }
  max_slope_angle_ = std::atan(steepest / cell_);
}

double GridTerrain::height(const Vec2& xy) const {
  double gx = (xy.x() - origin_.x()) / cell_;
  double gy = (xy.y() - origin_.y()) / cell_;
  if (std::isnan(gx) || std::isnan(gy)) return std::numeric_limits<double>::quiet_NaN();
  gx = std::clamp(gx, 0.0, columns_ - 1.0);
  gy = std::clamp(gy, 0.0, rows_ - 1.0);
  const int i = std::min(static_cast<int>(gx), columns_ - 2);
  const int j = std::min(static_cast<int>(gy), rows_ - 2);
  const double u = gx - i, v = gy - j;
  const double h00 = at(i, j), h10 = at(i + 1, j), h01 = at(i, j + 1), h11 = at(i + 1, j + 1);
  return h00 + (h10 - h00) * u + (h01 - h00) * v + (h00 - h10 - h01 + h11) * u * v;
}

// Exact, not sampled: the horizontal projection of the ray is walked cell by cell in the order it
// crosses them (Amanatides and Woo's grid traversal), so every cell it touches is examined, and a
// ridge one cell wide cannot fall between two samples. In each cell the ray is compared with the
// whole bilinear patch over the part of the ray inside that cell: along a straight line the
// patch is a quadratic in the ray parameter t, so h(t) - z(t) is a quadratic too, and its
// largest value is at an end of that part (the cell crossings) or at its vertex. The surface is
// continuous across cell edges, so checking every part checks the whole ray.
bool GridTerrain::line_of_sight(const Vec3& from, const Vec3& to) const {
  if (!from.allFinite() || !to.allFinite()) return false;
  // Grid coordinates: node (i, j) is at integer (i, j); cell (i, j) spans [i, i+1) x [j, j+1).
  const double gx0 = (from.x() - origin_.x()) / cell_;
  const double gy0 = (from.y() - origin_.y()) / cell_;
  const double gdx = (to.x() - from.x()) / cell_;
  const double gdy = (to.y() - from.y()) / cell_;
  const double z0 = from.z();
  const double dz = to.z() - from.z();
  // Cell indices are ints: a ray a hundred million cells away is a caller's bug, not a view.
  constexpr double kFar = 1e8;
  if (std::abs(gx0) > kFar || std::abs(gy0) > kFar || std::abs(gx0 + gdx) > kFar ||
      std::abs(gy0 + gdy) > kFar) {
    return false;
  }

  const auto node_i = [&](int i) { return std::clamp(i, 0, columns_ - 1); };
  const auto node_j = [&](int j) { return std::clamp(j, 0, rows_ - 1); };
  // Outside the node rectangle the clamped corners make a patch constant across the clamped
  // direction (a = c = 0 or b = c = 0 exactly), so the same algebra holds there unchanged.
  const auto patch = [&](int i, int j) {
    const int i0 = node_i(i), i1 = node_i(i + 1), j0 = node_j(j), j1 = node_j(j + 1);
    const double h00 = at(i0, j0), h10 = at(i1, j0), h01 = at(i0, j1), h11 = at(i1, j1);
    return Patch{h00, h10 - h00, h01 - h00, h00 - h10 - h01 + h11,
                 std::max(std::max(h00, h10), std::max(h01, h11))};
  };
  // Does the ray pass below the patch of cell (i, j) for t in [ta, tb]?
  const auto blocked_in = [&](int i, int j, double ta, double tb) {
    const Patch p = patch(i, j);
    // Cheap rejection first: a ray above the highest corner cannot touch the patch. For a camera
    // high above the ground this skips almost every cell.
    if (std::min(z0 + dz * ta, z0 + dz * tb) > p.top + kClearance) return false;
    const double u0 = gx0 - i, v0 = gy0 - j;  // local coordinates at t = 0
    // h(t) - z(t) = qa t^2 + qb t + qc
    const double qa = p.c * gdx * gdy;
    const double qb = p.a * gdx + p.b * gdy + p.c * (u0 * gdy + v0 * gdx) - dz;
    const double qc = p.h00 + p.a * u0 + p.b * v0 + p.c * u0 * v0 - z0;
    const auto q = [&](double t) { return (qa * t + qb) * t + qc; };
    double worst = std::max(q(ta), q(tb));
    if (qa < 0.0) {
      const double vertex = -qb / (2.0 * qa);
      if (vertex > ta && vertex < tb) worst = std::max(worst, q(vertex));
    }
    return worst > kClearance;
  };

  int i = static_cast<int>(std::floor(gx0));
  int j = static_cast<int>(std::floor(gy0));
  const int step_i = gdx > 0.0 ? 1 : -1;
  const int step_j = gdy > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // t at which the ray leaves cell column i (row j); recomputed from the boundary each time
  // rather than accumulated, so that long rays do not drift off the cell edges.
  const auto next_x = [&](int ci) {
    if (gdx == 0.0) return kNever;
    return ((step_i > 0 ? ci + 1 : ci) - gx0) / gdx;
  };
  const auto next_y = [&](int cj) {
    if (gdy == 0.0) return kNever;
    return ((step_j > 0 ? cj + 1 : cj) - gy0) / gdy;
  };
  double t = 0.0;
  double tx = next_x(i), ty = next_y(j);
  for (;;) {
    const double t_exit = std::min({tx, ty, 1.0});
    if (blocked_in(i, j, t, t_exit)) return false;
    if (t_exit >= 1.0) return true;
    // On a tie (the ray passes exactly through a node) x steps first and the diagonal cell is
    // entered on the next pass; the zero-length visit in between only re-checks that node.
    if (tx <= ty) {
      i += step_i;
      tx = next_x(i);
    } else {
      j += step_j;
      ty = next_y(j);
    }
    t = t_exit;
  }
}

}  // namespace uavcov
