#pragma once
// The world's part of a mission: the targets' ground truth and every UAV's camera (what it sees,
// with the measurement error). Used by uavcov-world and by the in-process runner.
#include "messages.hpp"
#include "scenario.hpp"
#include "target_motion.hpp"
#include "terrain.hpp"

#include <memory>
#include <vector>

namespace uavcov {

// One UAV's horizontal position at a tick, as the camera and the coverage count need it.
struct UavPosition {
  UavId uav = 0;
  Vec2 position = Vec2::Zero();
};

// Ground-truth coverage at one tick: which UAVs see each target (in truth order).
struct TickCoverage {
  std::vector<std::vector<UavId>> seen_by;
  std::vector<std::vector<UavId>> occluded_for;  // inside the footprint, hidden by the terrain
};

// The definition of coverage (DESIGN.md): target j is covered when some UAV sees it. The world's
// camera and the monitor's independent count both call this.
TickCoverage compute_coverage(const CameraSpec& camera, const Terrain& terrain,
                              const std::vector<TargetTruth>& truth,
                              const std::vector<UavPosition>& uavs);
// The same into `out`, whose vectors keep their capacity from tick to tick: a loop that passes
// the same TickCoverage every tick allocates nothing once the lists have grown.
void compute_coverage(const CameraSpec& camera, const Terrain& terrain,
                      const std::vector<TargetTruth>& truth, const std::vector<UavPosition>& uavs,
                      TickCoverage& out);

class WorldSim {
 public:
  // @throws std::runtime_error when the camera altitude breaks condition (21).
  WorldSim(const Scenario& scenario, std::shared_ptr<const Terrain> terrain);

  const Scenario& scenario() const { return scenario_; }
  const Terrain& terrain() const { return *terrain_; }
  std::shared_ptr<const Terrain> terrain_ptr() const { return terrain_; }
  const std::vector<TargetMotion>& targets() const { return targets_; }

  // Ground truth of every target at tick k, sorted by target id.
  std::vector<TargetTruth> truth(Tick k) const;
  // The same into `out` (resized to the number of targets; no allocation once it has them).
  void truth(Tick k, std::vector<TargetTruth>& out) const;

  // The camera frames of tick k for the given UAVs (same order), with measurement errors drawn
  // from the seed per (tick, UAV, target), so the order of the calls does not matter.
  std::vector<CameraFrame> camera_frames(Tick k, const std::vector<TargetTruth>& truth,
                                         const std::vector<UavPosition>& uavs,
                                         const TickCoverage& coverage) const;
  // The same into `out` (resized to the UAVs; each frame's sightings keep their capacity).
  void camera_frames(Tick k, const std::vector<TargetTruth>& truth,
                     const std::vector<UavPosition>& uavs, const TickCoverage& coverage,
                     std::vector<CameraFrame>& out) const;

 private:
  Scenario scenario_;
  std::shared_ptr<const Terrain> terrain_;
  std::vector<TargetMotion> targets_;  // sorted by id
};

}  // namespace uavcov
