#include "target_motion.hpp"

#include "counter_rng.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavcov {

namespace {
constexpr std::uint64_t kSpeedStream = 0x5350454544ULL;  // "SPEED"
constexpr std::uint64_t kWalkStream = 0x57414C4BULL;     // "WALK"
constexpr std::uint64_t kRoadStream = 0x524F4144ULL;     // "ROAD"

// Standard normal from two counter draws (Box-Muller).
double standard_normal(std::uint64_t bits) {
  const double u1 = 1.0 - unit_uniform(bits);  // (0, 1]
  const double u2 = unit_uniform(splitmix64(bits));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// Reflection of an unfolded coordinate into [0, size] (a triangle wave), and the sign its
// velocity has there.
double reflect(double x, double size, double* sign) {
  *sign = 1.0;
  if (!(size > 0.0)) return 0.0;
  double m = std::fmod(x, 2.0 * size);
  if (m < 0.0) m += 2.0 * size;
  if (m > size) {
    *sign = -1.0;
    return 2.0 * size - m;
  }
  return m;
}

PathSpec placeholder_path(const Vec2& at) {
  PathSpec p;
  p.kind = PathKind::polyline;
  p.points = {at, at + Vec2(1.0, 0.0)};
  return p;
}

}  // namespace

TargetMotion::TargetMotion(const TargetSpec& spec, std::uint64_t seed)
    : id_(spec.id),
      path_(spec.path),
      speed_(spec.speed),
      start_arc_(spec.phase * path_.period()),
      variation_(spec.speed_variation) {
  if (spec.motion.kind != MotionKind::path) {
    throw std::invalid_argument("target " + std::to_string(spec.id) +
                                ": a motion off a fixed path needs the scenario");
  }
  const auto id = static_cast<std::uint64_t>(spec.id);
  // Speed fluctuations with periods of one to three minutes: slow against the sampling time,
  // fast against a 500 s mission.
  const double period = 60.0 + 120.0 * unit_uniform(hash_counter(seed, {kSpeedStream, id, 0}));
  omega_ = 2.0 * kPi / period;
  phi_ = 2.0 * kPi * unit_uniform(hash_counter(seed, {kSpeedStream, id, 1}));
  cos_phi_ = std::cos(phi_);
}

TargetMotion::TargetMotion(const TargetSpec& spec, const Scenario& scenario)
    : id_(spec.id),
      kind_(spec.motion.kind),
      path_(spec.motion.kind == MotionKind::path
                ? spec.path
                : spec.motion.kind == MotionKind::roads ? draw_route(spec, scenario)
                                                        : placeholder_path(spec.motion.start)),
      speed_(spec.speed),
      start_arc_(spec.motion.kind == MotionKind::path ? spec.phase * path_.period() : 0.0),
      variation_(spec.speed_variation),
      region_(scenario.region) {
  const auto id = static_cast<std::uint64_t>(spec.id);
  const std::uint64_t seed = scenario.seed;
  const double period = 60.0 + 120.0 * unit_uniform(hash_counter(seed, {kSpeedStream, id, 0}));
  omega_ = 2.0 * kPi / period;
  phi_ = 2.0 * kPi * unit_uniform(hash_counter(seed, {kSpeedStream, id, 1}));
  cos_phi_ = std::cos(phi_);
  if (kind_ == MotionKind::random_walk) draw_random_walk(spec, scenario);
}

void TargetMotion::draw_random_walk(const TargetSpec& spec, const Scenario& scenario) {
  const MotionSpec& m = spec.motion;
  const auto id = static_cast<std::uint64_t>(spec.id);
  const double leg_time = m.leg_time > 0.0 ? m.leg_time : 5.0;
  const auto count = static_cast<std::size_t>(std::ceil(scenario.duration / leg_time)) + 1;
  legs_.reserve(count);
  double heading = 2.0 * kPi * unit_uniform(hash_counter(scenario.seed, {kWalkStream, id, 0, 0}));
  Leg leg;
  leg.from = m.start;
  for (std::size_t k = 0; k < count; ++k) {
    const auto kk = static_cast<std::uint64_t>(k);
    if (k > 0) heading += m.turn_sigma * standard_normal(hash_counter(scenario.seed, {kWalkStream, id, 1, kk}));
    const double u = unit_uniform(hash_counter(scenario.seed, {kWalkStream, id, 2, kk}));
    const double speed = m.speed_max * (0.5 + 0.5 * u);  // <= speed_max by construction
    leg.start = static_cast<double>(k) * leg_time;
    leg.velocity = speed * Vec2(std::cos(heading), std::sin(heading));
    legs_.push_back(leg);
    // The next leg starts where this one ends, heading the way the reflections left it.
    const Vec2 end = leg.from + leg.velocity * leg_time;
    double sx = 1.0;
    double sy = 1.0;
    const Vec2 folded(reflect(end.x(), region_.width, &sx), reflect(end.y(), region_.height, &sy));
    const Vec2 out(sx * leg.velocity.x(), sy * leg.velocity.y());
    heading = std::atan2(out.y(), out.x());
    leg.arc += speed * leg_time;
    leg.from = folded;
  }
}

PathSpec TargetMotion::draw_route(const TargetSpec& spec, const Scenario& scenario) {
  const RoadNetwork& roads = scenario.roads;
  const auto n = static_cast<int>(roads.nodes.size());
  const int start = spec.motion.start_node;
  if (start < 0 || start >= n) {
    throw std::invalid_argument("target " + std::to_string(spec.id) + ": road start node out of range");
  }
  std::vector<std::vector<int>> next(static_cast<std::size_t>(n));
  for (const auto& [a, b] : roads.edges) {
    if (a < 0 || b < 0 || a >= n || b >= n || a == b) {
      throw std::invalid_argument("road edge between invalid nodes");
    }
    next[static_cast<std::size_t>(a)].push_back(b);
    next[static_cast<std::size_t>(b)].push_back(a);
  }
  for (auto& list : next) std::sort(list.begin(), list.end());  // draws do not depend on file order
  if (next[static_cast<std::size_t>(start)].empty()) {
    throw std::invalid_argument("target " + std::to_string(spec.id) + ": road start node has no edge");
  }
  // Long enough for the fastest the speed fluctuation allows over the whole mission.
  const double needed = spec.speed * (1.0 + std::abs(spec.speed_variation)) * scenario.duration + 1.0;
  const auto id = static_cast<std::uint64_t>(spec.id);
  PathSpec route;
  route.kind = PathKind::polyline;
  route.points.push_back(roads.nodes[static_cast<std::size_t>(start)]);
  int previous = -1;
  int at = start;
  double length = 0.0;
  for (std::uint64_t step = 0; length < needed || route.points.size() < 2; ++step) {
    // A random turn: any road out of the node but the one arrived by, unless it is a dead end.
    std::vector<int> choices;
    for (int c : next[static_cast<std::size_t>(at)]) {
      if (c != previous) choices.push_back(c);
    }
    if (choices.empty()) choices.push_back(previous);
    const double u = unit_uniform(hash_counter(scenario.seed, {kRoadStream, id, step}));
    const auto pick = std::min(choices.size() - 1, static_cast<std::size_t>(u * static_cast<double>(choices.size())));
    previous = at;
    at = choices[pick];
    const Vec2& p = roads.nodes[static_cast<std::size_t>(at)];
    const double segment = (p - route.points.back()).norm();
    if (!(segment > 0.0)) throw std::invalid_argument("road edge of zero length");
    length += segment;
    route.points.push_back(p);
  }
  return route;
}

const TargetMotion::Leg& TargetMotion::leg_at(double t) const {
  auto it = std::upper_bound(legs_.begin(), legs_.end(), t,
                             [](double time, const Leg& l) { return time < l.start; });
  if (it != legs_.begin()) --it;
  return *it;
}

double TargetMotion::arc(double t) const {
  if (kind_ == MotionKind::random_walk) {
    const Leg& l = leg_at(t);
    return l.arc + l.velocity.norm() * std::max(0.0, t - l.start);
  }
  return path_arc(t, omega_ * t + phi_);
}

double TargetMotion::path_arc(double t, double angle) const {
  const double drift = variation_ * (cos_phi_ - std::cos(angle)) / omega_;
  return start_arc_ + speed_ * (t + drift);
}

TargetMotion::State TargetMotion::state(double t) const {
  if (kind_ == MotionKind::random_walk) {
    const Leg& l = leg_at(t);
    const Vec2 p = l.from + l.velocity * (t - l.start);
    double sx = 1.0;
    double sy = 1.0;
    const Vec2 folded(reflect(p.x(), region_.width, &sx), reflect(p.y(), region_.height, &sy));
    return {folded, Vec2(sx * l.velocity.x(), sy * l.velocity.y())};
  }
  // position(t) and velocity(t) with the arc, the fold and the segment found once.
  const double angle = omega_ * t + phi_;
  const double s = path_arc(t, angle);
  const TargetPath::Pose pose = path_.pose(s);
  if (!path_.moving(s)) return {pose.position, Vec2::Zero()};
  return {pose.position, speed_ * (1.0 + variation_ * std::sin(angle)) * pose.direction};
}

double TargetMotion::speed(double t) const {
  if (kind_ == MotionKind::random_walk) return velocity(t).norm();
  if (!path_.moving(arc(t))) return 0.0;
  return speed_ * (1.0 + variation_ * std::sin(omega_ * t + phi_));
}

Vec2 TargetMotion::position(double t) const {
  if (kind_ != MotionKind::random_walk) return path_.position(arc(t));
  const Leg& l = leg_at(t);
  const Vec2 p = l.from + l.velocity * (t - l.start);
  double sx = 1.0;
  double sy = 1.0;
  return {reflect(p.x(), region_.width, &sx), reflect(p.y(), region_.height, &sy)};
}

Vec2 TargetMotion::velocity(double t) const {
  if (kind_ == MotionKind::random_walk) {
    const Leg& l = leg_at(t);
    const Vec2 p = l.from + l.velocity * (t - l.start);
    double sx = 1.0;
    double sy = 1.0;
    reflect(p.x(), region_.width, &sx);
    reflect(p.y(), region_.height, &sy);
    return {sx * l.velocity.x(), sy * l.velocity.y()};
  }
  const double s = arc(t);
  if (!path_.moving(s)) return Vec2::Zero();
  return speed(t) * path_.direction(s);
}

}  // namespace uavcov
