#pragma once
// Ground truth of a target's motion: along its path at about constant speed. The speed varies
// smoothly, v(t) = v0 (1 + a sin(w t + phi)), with w and phi drawn from the seed, so that a
// measured speed goes stale the way the paper's epsilon bound expects.
#include "scenario.hpp"
#include "target_path.hpp"

#include <cstdint>

namespace uavcov {

class TargetMotion {
 public:
  TargetMotion(const TargetSpec& spec, std::uint64_t seed);

  TargetId id() const { return id_; }
  const TargetPath& path() const { return path_; }
  double nominal_speed() const { return speed_; }

  // Unfolded arc coordinate at time t (closed form of the integral of v(t)).
  double arc(double t) const;
  double speed(double t) const;
  Vec2 position(double t) const { return path_.position(arc(t)); }
  Vec2 velocity(double t) const;

 private:
  TargetId id_;
  TargetPath path_;
  double speed_;
  double start_arc_;
  double variation_;
  double omega_;
  double phi_;
};

}  // namespace uavcov
