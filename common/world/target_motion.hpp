#pragma once
// Ground truth of a target's motion. On a path (the paper): along it at about constant speed,
// v(t) = v0 (1 + a sin(w t + phi)), with w and phi drawn from the seed, so that a measured speed
// goes stale the way the paper's epsilon bound expects. Off any fixed path: a random walk of
// straight legs reflected at the region's edges, or random turns on a road network. Every draw
// is a counter-based function of (seed, target, index), so the motion is a pure function of t.
#include "scenario.hpp"
#include "target_path.hpp"

#include <cstdint>
#include <vector>

namespace uavcov {

class TargetMotion {
 public:
  // A target on a fixed path (motion.kind == path).
  TargetMotion(const TargetSpec& spec, std::uint64_t seed);
  // Any motion kind: the region bounds a random walk, the roads carry a road target, and the
  // random motions are drawn for `scenario.duration` (the last leg or road goes on after it).
  TargetMotion(const TargetSpec& spec, const Scenario& scenario);

  TargetId id() const { return id_; }
  MotionKind kind() const { return kind_; }
  // The path followed: the scenario's for kind path, the drawn route for kind roads.
  // @pre kind() != random_walk
  const TargetPath& path() const { return path_; }
  double nominal_speed() const { return speed_; }

  // Unfolded arc coordinate at time t (closed form of the integral of v(t)); for a random walk
  // the distance travelled.
  double arc(double t) const;
  double speed(double t) const;
  Vec2 position(double t) const;
  Vec2 velocity(double t) const;
  // position(t) and velocity(t) in one call, equal to them bit for bit and about three times
  // cheaper (the world asks both of every target every tick).
  struct State {
    Vec2 position;
    Vec2 velocity;
  };
  State state(double t) const;

 private:
  struct Leg {
    double start = 0.0;         // s
    Vec2 from = Vec2::Zero();   // folded into the region
    Vec2 velocity = Vec2::Zero();  // unfolded: the fold reflects it at the edges
    double arc = 0.0;           // distance travelled before the leg
  };
  void draw_random_walk(const TargetSpec& spec, const Scenario& scenario);
  static PathSpec draw_route(const TargetSpec& spec, const Scenario& scenario);
  const Leg& leg_at(double t) const;
  // arc(t) on a path, given omega t + phi.
  double path_arc(double t, double angle) const;

  TargetId id_;
  MotionKind kind_ = MotionKind::path;
  TargetPath path_;
  double speed_;
  double start_arc_;
  double variation_;
  double omega_;
  double phi_;
  double cos_phi_ = 1.0;  // cos(phi_), constant in arc(t)
  RegionSpec region_;
  std::vector<Leg> legs_;  // random walk
};

}  // namespace uavcov
