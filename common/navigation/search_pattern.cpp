#include "search_pattern.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace uavcov {

double search_spacing(double footprint_radius) { return footprint_radius * std::sqrt(2.0); }

SearchPattern expanding_search(const Vec2& center, const Mat2& covariance,
                               double footprint_radius, const RegionSpec& region,
                               const Vec2& heading) {
  SearchPattern out;
  const double s = search_spacing(footprint_radius);
  out.spacing = s;

  const Eigen::SelfAdjointEigenSolver<Mat2> eig(0.5 * (covariance + covariance.transpose()));
  double sigma_major = 0.0;
  double sigma_minor = 0.0;
  Vec2 major = Vec2::Zero();
  if (eig.info() == Eigen::Success) {
    sigma_minor = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
    sigma_major = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
    major = eig.eigenvectors().col(1);
  }
  // The swath the UAV flew to get here was just seen: the first leg goes on ahead.
  const Vec2 ahead = heading.norm() > 0.0 ? Vec2(heading.normalized()) : Vec2(1.0, 0.0);
  if (sigma_major - sigma_minor >= s / 2.0 && major.allFinite() && major.norm() > 0.0) {
    // Stretched (a0 >= 1): the first leg goes to the end at -a0 u, so -u is the end ahead.
    major.normalize();
    out.major_axis = major.dot(ahead) > 0.0 ? Vec2(-major) : major;
  } else {
    // About round: nothing to stretch along, so straight on.
    out.major_axis = ahead;
  }
  const double span = std::hypot(region.width, region.height);
  const double excess = std::min(2.0 * (sigma_major - sigma_minor), span);
  const int a0 = static_cast<int>(std::floor(excess / s));
  out.seed_half_cells = a0;
  const Vec2 u = out.major_axis;

  // Edge lanes R / sqrt(2) in from the edges, so that even the region's corners are in view.
  const double margin = footprint_radius / std::sqrt(2.0);
  const double hx = std::min(margin, region.width / 2.0);
  const double hy = std::min(margin, region.height / 2.0);
  const auto clamp = [&](const Vec2& p) {
    return Vec2(std::clamp(p.x(), hx, region.width - hx), std::clamp(p.y(), hy, region.height - hy));
  };
  const auto inside = [&](const Vec2& p) { return (clamp(p) - p).norm() <= 1e-9; };
  const auto add = [&](const Vec2& p) {
    const Vec2 q = clamp(p);
    if (out.waypoints.empty() || (out.waypoints.back() - q).norm() > 1e-9) out.waypoints.push_back(q);
  };
  const Vec2 corners[4] = {{0.0, 0.0}, {region.width, 0.0}, {0.0, region.height},
                           {region.width, region.height}};

  // One expanding square with first-leg half-length a0 along axis u. The u-legs are lanes at
  // v = 0, +1, -1, +2, ... spacings and the v-legs lanes at u = +(a0 + 1), -(a0 + 1),
  // +(a0 + 2), ...; each lane is seen half a spacing either side (the camera sweeps R). After n_u u-legs and n_v v-legs
  // the band |v| <= (floor((n_u - 1) / 2) + 1/2) s, |u| <= (a0 + floor(n_v / 2) + 1/2) s is
  // seen. Returns the radius of the disc about the centre seen when it stopped.
  //   clamped: waypoints outside are clamped into the region (lanes along its axes stay lanes);
  //            it ends when the band holds the region.
  //   not clamped: it stops before the first leg that would leave the region.
  //   skip: legs with both ends within this distance of the centre are not flown (already seen).
  const auto spiral = [&](const Vec2& axis, int a, bool clamped, double skip) {
    const Vec2 w(-axis.y(), axis.x());
    const auto band = [&](int n_u, int n_v) {
      return std::pair<double, double>{(a + n_v / 2 + 0.5) * s,
                                       n_u > 0 ? ((n_u - 1) / 2 + 0.5) * s : 0.0};
    };
    const auto encloses = [&](int n_u, int n_v) {
      const auto [u_half, v_half] = band(n_u, n_v);
      for (const Vec2& c : corners) {
        const Vec2 d = c - center;
        if (std::abs(d.dot(axis)) > u_half || std::abs(d.dot(w)) > v_half) return false;
      }
      return true;
    };
    Vec2 at = center - a * s * axis;
    if (!clamped && !inside(at)) return 0.0;
    if ((at - center).norm() > skip) add(at);
    const Vec2 directions[4] = {axis, w, -axis, -w};
    for (int leg = 0; leg < 100000; ++leg) {  // a guard only: a finite region ends it sooner
      const int m = leg / 2 + 1;
      const int cells = leg % 2 == 0 ? 2 * a + m : m;
      const Vec2 from = at;
      at += cells * s * directions[leg % 4];
      if (!clamped && !inside(at)) {
        const auto [u_half, v_half] = band((leg + 1) / 2, leg / 2);
        return std::min(u_half, v_half);
      }
      if ((from - center).norm() > skip || (at - center).norm() > skip) {
        if ((from - center).norm() <= skip) add(from);
        add(at);
      }
      if (encloses(leg / 2 + 1, (leg + 1) / 2)) break;
    }
    return std::numeric_limits<double>::infinity();
  };

  add(center);
  const bool aligned = std::abs(u.x()) < 1e-12 || std::abs(u.y()) < 1e-12;
  if (aligned) {
    spiral(u, a0, true, -1.0);
  } else {
    // Lanes oblique to the region's edges cannot be clamped without leaving gaps: the oblique
    // square shapes the core of the search, as far as it stays inside; an axis-aligned square
    // then covers the rest, skipping the legs the core has seen.
    const double core = spiral(u, a0, false, -1.0);
    spiral(Vec2(1.0, 0.0), 0, true, core - s / 2.0);
  }
  return out;
}

SearchFollower::SearchFollower(SearchPattern pattern, double arrive_radius, double turn_radius,
                               double pass_radius)
    : pattern_(std::move(pattern)),
      arrive_radius_(arrive_radius),
      turn_radius_(turn_radius),
      pass_radius_(pass_radius) {}

Vec2 SearchFollower::target(const Vec2& position, const Vec2& heading) {
  const auto reached = [&](const Vec2& waypoint) {
    const Vec2 a = waypoint - position;
    const double d = a.norm();
    if (d <= arrive_radius_) return true;
    // Inside a turning circle of radius rho tangent to the heading: d < 2 rho |sin theta|.
    return turn_radius_ > 0.0 && d <= pass_radius_ &&
           d * d < 2.0 * turn_radius_ * std::abs(cross(heading, a));
  };
  while (index_ < pattern_.waypoints.size() && reached(pattern_.waypoints[index_])) ++index_;
  if (finished()) return pattern_.waypoints.empty() ? position : pattern_.waypoints.back();
  return pattern_.waypoints[index_];
}

}  // namespace uavcov
