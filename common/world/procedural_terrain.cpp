#include "procedural_terrain.hpp"

#include "counter_rng.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uavcov {

namespace {

constexpr std::uint64_t kHillStream = 0x48494C4CULL;   // "HILL"
constexpr std::uint64_t kRidgeStream = 0x52494447ULL;  // "RIDG"

// Counter draws, not a stateful engine: hill k is the same whatever the number of ridges.
double draw(std::uint64_t seed, std::uint64_t stream, int item, int field) {
  return unit_uniform(hash_counter(seed, {stream, static_cast<std::uint64_t>(item),
                                          static_cast<std::uint64_t>(field)}));
}

struct Bump {
  Vec2 a = Vec2::Zero();  // a hill is the segment a-a, a ridge a-b
  Vec2 b = Vec2::Zero();
  double sigma = 1.0;     // m, width of the Gaussian profile
  double amplitude = 1.0; // relative; the sum is rescaled to max_height
};

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

double nodes_along(double extent, double cell) {
  // Nodes from 0 to at least `extent`; the 1e-9 keeps 100 / 0.1 at 1001 nodes, not 1002.
  return std::ceil(extent / cell - 1e-9) + 1.0;
}

}  // namespace

GridTerrain generate_procedural_terrain(const TerrainSpec& spec, const RegionSpec& region) {
  const double cell = spec.resolution;
  const double columns_d = nodes_along(region.width, cell);
  const double rows_d = nodes_along(region.height, cell);
  if (!(cell > 0.0) || columns_d * rows_d > static_cast<double>(kMaxGridNodes)) {
    throw std::runtime_error("procedural terrain: a grid at resolution " + std::to_string(cell) +
                             " m over a " + std::to_string(region.width) + " x " +
                             std::to_string(region.height) + " m region needs more than the " +
                             std::to_string(kMaxGridNodes) +
                             " nodes the terrain topic carries; raise terrain.resolution");
  }
  const int columns = static_cast<int>(columns_d);
  const int rows = static_cast<int>(rows_d);

  std::vector<Bump> bumps;
  for (int k = 0; k < spec.hills; ++k) {
    Bump h;
    h.a = Vec2(region.width * draw(spec.seed, kHillStream, k, 0),
               region.height * draw(spec.seed, kHillStream, k, 1));
    h.b = h.a;
    // Radius in [0.6, 1.4] x hill_radius; the Gaussian's sigma is half the radius, so a hill
    // has all but 14% of its height within its radius.
    h.sigma = 0.5 * spec.hill_radius * (0.6 + 0.8 * draw(spec.seed, kHillStream, k, 2));
    h.amplitude = 0.4 + 0.6 * draw(spec.seed, kHillStream, k, 3);
    bumps.push_back(h);
  }
  const double span = std::min(region.width, region.height);
  for (int k = 0; k < spec.ridges; ++k) {
    Bump r;
    const Vec2 centre(region.width * draw(spec.seed, kRidgeStream, k, 0),
                      region.height * draw(spec.seed, kRidgeStream, k, 1));
    const double angle = kPi * draw(spec.seed, kRidgeStream, k, 2);
    const double half = 0.5 * span * (0.3 + 0.4 * draw(spec.seed, kRidgeStream, k, 3));
    const Vec2 along(std::cos(angle), std::sin(angle));
    r.a = centre - half * along;
    r.b = centre + half * along;
    // Ridges are half as wide as hills: long, narrower obstacles that can hide a target.
    r.sigma = 0.25 * spec.hill_radius * (0.6 + 0.8 * draw(spec.seed, kRidgeStream, k, 4));
    r.amplitude = 0.5 + 0.5 * draw(spec.seed, kRidgeStream, k, 5);
    bumps.push_back(r);
  }

  std::vector<double> sum(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), 0.0);
  double highest = 0.0;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const Vec2 p(i * cell, j * cell);
      double h = 0.0;
      for (const Bump& b : bumps) {
        const double d = distance_to_segment(p, b.a, b.b) / b.sigma;
        h += b.amplitude * std::exp(-0.5 * d * d);
      }
      sum[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns) +
          static_cast<std::size_t>(i)] = h;
      highest = std::max(highest, h);
    }
  }
  const double scale = highest > 0.0 ? spec.max_height / highest : 0.0;
  std::vector<float> heights(sum.size());
  for (std::size_t n = 0; n < sum.size(); ++n) heights[n] = static_cast<float>(sum[n] * scale);
  return GridTerrain(columns, rows, Vec2::Zero(), cell, std::move(heights));
}

}  // namespace uavcov
