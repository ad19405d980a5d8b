#include "target_motion.hpp"

#include "counter_rng.hpp"

#include <cmath>

namespace uavcov {

namespace {
constexpr std::uint64_t kSpeedStream = 0x5350454544ULL;  // "SPEED"
}

TargetMotion::TargetMotion(const TargetSpec& spec, std::uint64_t seed)
    : id_(spec.id),
      path_(spec.path),
      speed_(spec.speed),
      start_arc_(spec.phase * path_.period()),
      variation_(spec.speed_variation) {
  const auto id = static_cast<std::uint64_t>(spec.id);
  // Speed fluctuations with periods of one to three minutes: slow against the sampling time,
  // fast against a 500 s mission.
  const double period = 60.0 + 120.0 * unit_uniform(hash_counter(seed, {kSpeedStream, id, 0}));
  omega_ = 2.0 * kPi / period;
  phi_ = 2.0 * kPi * unit_uniform(hash_counter(seed, {kSpeedStream, id, 1}));
}

double TargetMotion::arc(double t) const {
  const double drift = variation_ * (std::cos(phi_) - std::cos(omega_ * t + phi_)) / omega_;
  return start_arc_ + speed_ * (t + drift);
}

double TargetMotion::speed(double t) const {
  if (!path_.moving(arc(t))) return 0.0;
  return speed_ * (1.0 + variation_ * std::sin(omega_ * t + phi_));
}

Vec2 TargetMotion::velocity(double t) const {
  const double s = arc(t);
  if (!path_.moving(s)) return Vec2::Zero();
  return speed(t) * path_.direction(s);
}

}  // namespace uavcov
