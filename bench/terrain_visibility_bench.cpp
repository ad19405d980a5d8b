// The visibility query (GridTerrain::line_of_sight) on a 1000 x 1000 grid: camera rays of a
// typical length and rays across the whole grid. docs/benchmarks.md has the figures.
#include "counter_rng.hpp"
#include "grid_terrain.hpp"
#include "procedural_terrain.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace uavcov {
namespace {

// 1000 x 1000 nodes of 0.1 m over a 99.9 m square: fig10-like hills (4 m) and ridges.
const GridTerrain& grid() {
  static const GridTerrain g = [] {
    TerrainSpec spec;
    spec.seed = 3;
    spec.hills = 8;
    spec.ridges = 2;
    spec.max_height = 4.0;
    spec.hill_radius = 15.0;
    spec.resolution = 0.1;
    return generate_procedural_terrain(spec, RegionSpec{99.9, 99.9});
  }();
  return g;
}

struct Ray {
  Vec3 from, to;
};

double uniform(std::uint64_t k, std::uint64_t field, double lo, double hi) {
  return lo + (hi - lo) * unit_uniform(hash_counter(7, {k, field}));
}

Vec3 on_ground(const Vec2& p) { return Vec3(p.x(), p.y(), grid().height(p)); }

// A UAV at Z = 20 m and a target on the ground inside its footprint (R = 20 m at alpha = 90 deg):
// at most 200 cells of horizontal run.
std::vector<Ray> camera_rays() {
  std::vector<Ray> rays;
  for (std::uint64_t k = 0; k < 4096; ++k) {
    const Vec2 q(uniform(k, 0, 20.0, 80.0), uniform(k, 1, 20.0, 80.0));
    const double rho = 20.0 * std::sqrt(uniform(k, 2, 0.0, 1.0));
    const double phi = uniform(k, 3, 0.0, 2.0 * kPi);
    const Vec2 uav = q + rho * Vec2(std::cos(phi), std::sin(phi));
    rays.push_back({Vec3(uav.x(), uav.y(), 20.0), on_ground(q)});
  }
  return rays;
}

// Corner to corner, about 1400 cells: from `eye` m (20: the camera's altitude, clear; 2 m over
// the ground: mostly blocked by a hill on the way) down to the ground at the opposite corner.
std::vector<Ray> diagonal_rays(bool low) {
  std::vector<Ray> rays;
  for (std::uint64_t k = 0; k < 1024; ++k) {
    const Vec2 a(uniform(k, 4, 0.0, 5.0), uniform(k, 5, 0.0, 5.0));
    const Vec2 b(uniform(k, 6, 94.9, 99.9), uniform(k, 7, 94.9, 99.9));
    const bool flip = (k & 1) != 0;
    const Vec2 eye = flip ? b : a, target = flip ? a : b;
    const double z = low ? grid().height(eye) + 2.0 : 20.0;
    rays.push_back({Vec3(eye.x(), eye.y(), z), on_ground(target)});
  }
  return rays;
}

void run(benchmark::State& state, const std::vector<Ray>& rays) {
  std::size_t n = 0;
  std::int64_t clear = 0;
  for (auto _ : state) {
    const Ray& r = rays[n++ % rays.size()];
    const bool seen = grid().line_of_sight(r.from, r.to);
    clear += seen ? 1 : 0;
    benchmark::DoNotOptimize(seen);
  }
  state.counters["clear_fraction"] =
      benchmark::Counter(static_cast<double>(clear) / static_cast<double>(state.iterations()));
  state.SetItemsProcessed(state.iterations());
}

void BM_LineOfSight_Camera(benchmark::State& state) {
  static const std::vector<Ray> rays = camera_rays();
  run(state, rays);
}
BENCHMARK(BM_LineOfSight_Camera);

void BM_LineOfSight_FullDiagonal(benchmark::State& state) {
  static const std::vector<Ray> rays = diagonal_rays(false);
  run(state, rays);
}
BENCHMARK(BM_LineOfSight_FullDiagonal);

void BM_LineOfSight_FullDiagonalLow(benchmark::State& state) {
  static const std::vector<Ray> rays = diagonal_rays(true);
  run(state, rays);
}
BENCHMARK(BM_LineOfSight_FullDiagonalLow);

}  // namespace
}  // namespace uavcov

BENCHMARK_MAIN();
