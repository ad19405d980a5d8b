#pragma once
// Plain value types shared by every algorithm in common/.
#include <Eigen/Core>

#include <cstdint>
#include <numbers>

namespace uavcov {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Ids are the ones written in the scenario (1-based in the paper's figures); they are also the
// tie-break order: "the smaller index" of the paper means the smaller id.
using UavId = std::int32_t;
using TargetId = std::int32_t;
using Tick = std::int64_t;

inline constexpr double kPi = std::numbers::pi;

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// 2-D cross product (z of the 3-D one): positive when b is counter-clockwise of a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace uavcov
