#pragma once
// Counter-based random numbers: a value is a pure function of (seed, stream, indices), so the
// world process and the in-process runner draw identical noise whatever order they ask in.
#include "types.hpp"

#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace uavcov {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

inline std::uint64_t hash_counter(std::uint64_t seed, std::initializer_list<std::uint64_t> parts) {
  std::uint64_t h = splitmix64(seed);
  for (std::uint64_t p : parts) h = splitmix64(h ^ p);
  return h;
}

// Uniform in [0, 1) from the top 53 bits.
inline double unit_uniform(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

// A point uniform in the disc of the given radius, from two counter draws.
inline Vec2 uniform_in_disc(std::uint64_t seed, std::initializer_list<std::uint64_t> parts,
                            double radius) {
  const std::uint64_t h = hash_counter(seed, parts);
  const double r = radius * std::sqrt(unit_uniform(h));
  const double angle = 2.0 * kPi * unit_uniform(splitmix64(h));
  return {r * std::cos(angle), r * std::sin(angle)};
}

}  // namespace uavcov
