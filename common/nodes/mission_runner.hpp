#pragma once
// The in-process runner: world, UAV agents and recorder composed without DDS, with messages
// passed exactly as the lockstep protocol passes them (DESIGN.md "Time"). It is the oracle of
// the determinism test and the engine of sweeps.
#include "mission_report.hpp"
#include "scenario.hpp"
#include "terrain.hpp"

#include <functional>
#include <memory>

namespace uavcov {

struct RunOptions {
  // Called every `progress_every` ticks with (tick, last tick, tau so far).
  std::function<void(Tick, Tick)> progress;
  Tick progress_every = 500;
};

MissionReport run_in_process(const Scenario& scenario, std::shared_ptr<const Terrain> terrain,
                             const RunOptions& options = {});

// Ticks between two belief snapshots (DESIGN.md "team belief": periodic).
Tick snapshot_interval(const Scenario& scenario);

}  // namespace uavcov
