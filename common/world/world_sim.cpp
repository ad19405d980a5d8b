#include "world_sim.hpp"

#include "camera.hpp"
#include "counter_rng.hpp"
#include "paper_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace uavcov {

namespace {
constexpr std::uint64_t kPositionNoise = 0x504F53ULL;  // "POS"
constexpr std::uint64_t kVelocityNoise = 0x56454CULL;  // "VEL"

// truth + uniform_in_disc(seed, parts, radius). With radius 0 the draw is (+-0, +-0), which
// changes no component but a -0.0 (to +0.0, for a +0 draw): so the draw is skipped exactly
// when that cannot happen, and the result is the same bit for bit (the paper's scenarios
// measure positions without error).
Vec2 with_error(const Vec2& truth, std::uint64_t seed, std::initializer_list<std::uint64_t> parts,
                double radius) {
  const auto negative_zero = [](double v) { return v == 0.0 && std::signbit(v); };
  if (radius == 0.0 && !negative_zero(truth.x()) && !negative_zero(truth.y())) return truth;
  return truth + uniform_in_disc(seed, parts, radius);
}
}  // namespace

TickCoverage compute_coverage(const CameraSpec& camera, const Terrain& terrain,
                              const std::vector<TargetTruth>& truth,
                              const std::vector<UavPosition>& uavs) {
  TickCoverage coverage;
  compute_coverage(camera, terrain, truth, uavs, coverage);
  return coverage;
}

void compute_coverage(const CameraSpec& camera, const Terrain& terrain,
                      const std::vector<TargetTruth>& truth, const std::vector<UavPosition>& uavs,
                      TickCoverage& out) {
  out.seen_by.resize(truth.size());
  out.occluded_for.resize(truth.size());
  const Footprint footprint(camera);
  for (std::size_t j = 0; j < truth.size(); ++j) {
    std::vector<UavId>& seen = out.seen_by[j];
    std::vector<UavId>& hidden = out.occluded_for[j];
    seen.clear();
    hidden.clear();
    const Vec3& target = truth[j].position;
    const double radius = footprint.radius(target.z());
    for (const UavPosition& u : uavs) {
      const Sighting s = camera_sighting(camera, terrain, u.position, target, radius);
      if (s.seen()) seen.push_back(u.uav);
      if (s.occluded) hidden.push_back(u.uav);
    }
  }
}

WorldSim::WorldSim(const Scenario& scenario, std::shared_ptr<const Terrain> terrain)
    : scenario_(scenario), terrain_(std::move(terrain)) {
  // The world is where every mission starts flying (uavcov-world and the in-process runner).
  require_condition_21(scenario_, *terrain_);
  targets_.reserve(scenario_.targets.size());
  for (const TargetSpec& t : scenario_.targets) targets_.emplace_back(t, scenario_);
  std::sort(targets_.begin(), targets_.end(),
            [](const TargetMotion& a, const TargetMotion& b) { return a.id() < b.id(); });
}

std::vector<TargetTruth> WorldSim::truth(Tick k) const {
  std::vector<TargetTruth> out;
  truth(k, out);
  return out;
}

void WorldSim::truth(Tick k, std::vector<TargetTruth>& out) const {
  const double t = scenario_.time_of(k);
  out.resize(targets_.size());
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    const TargetMotion& m = targets_[j];
    const TargetMotion::State x = m.state(t);
    out[j] = {m.id(), k, t, Vec3(x.position.x(), x.position.y(), terrain_->height(x.position)),
              x.velocity};
  }
}

std::vector<CameraFrame> WorldSim::camera_frames(Tick k, const std::vector<TargetTruth>& truth,
                                                 const std::vector<UavPosition>& uavs,
                                                 const TickCoverage& coverage) const {
  std::vector<CameraFrame> frames;
  camera_frames(k, truth, uavs, coverage, frames);
  return frames;
}

void WorldSim::camera_frames(Tick k, const std::vector<TargetTruth>& truth,
                             const std::vector<UavPosition>& uavs, const TickCoverage& coverage,
                             std::vector<CameraFrame>& frames) const {
  const double t = scenario_.time_of(k);
  const EstimationSpec& e = scenario_.estimation;
  frames.resize(uavs.size());
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    frames[i].uav = uavs[i].uav;
    frames[i].tick = k;
    frames[i].time = t;
    frames[i].seen.clear();
    frames[i].occluded = 0;
  }
  for (std::size_t j = 0; j < truth.size(); ++j) {
    const auto target = static_cast<std::uint64_t>(truth[j].target);
    const auto& seen = coverage.seen_by[j];
    const auto& hidden = coverage.occluded_for[j];
    // Most targets are in nobody's footprint.
    if (seen.empty() && hidden.empty()) continue;
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      const UavId uav = uavs[i].uav;
      if (std::find(hidden.begin(), hidden.end(), uav) != hidden.end()) ++frames[i].occluded;
      if (std::find(seen.begin(), seen.end(), uav) == seen.end()) continue;
      const auto u = static_cast<std::uint64_t>(uav);
      const auto tick = static_cast<std::uint64_t>(k);
      Observation o;
      o.target = truth[j].target;
      o.time = t;
      o.position = with_error(truth[j].position.head<2>(), scenario_.seed,
                              {kPositionNoise, tick, u, target}, e.position_error);
      o.velocity = with_error(truth[j].velocity, scenario_.seed,
                              {kVelocityNoise, tick, u, target}, e.speed_error);
      frames[i].seen.push_back(o);
    }
  }
}

}  // namespace uavcov
