#pragma once
// uavcov-world: owns the simulation clock, moves the targets, is every UAV's camera, and
// publishes the mission briefing (DESIGN.md "Processes"). A thin adapter: the simulation is
// common/world_sim; this class owns the DDS entities and the lockstep barrier.
#include "participant.hpp"
#include "scenario.hpp"
#include "stop_signal.hpp"
#include "wire_convert.hpp"

#include <memory>

namespace uavcov::world {

struct WorldConfig {
  Scenario scenario;
  wire::TimeMode mode = wire::TimeMode::lockstep;
  double rate = 1.0;              // real time: sim seconds per wall second
  double start_timeout = 60.0;    // s to wait for the roster's UAVs before tick 0
  double monitor_wait = 30.0;     // s to wait for a monitor before tick 0 (lockstep); 0: none
  double barrier_timeout = 1.0;   // s a lockstep tick waits for a UAV before going on without it
  bool quiet = false;
  wire::BusOptions bus;
};

class WorldNode {
 public:
  WorldNode(WorldConfig config, wire::StopSignal& stop);
  ~WorldNode();
  WorldNode(const WorldNode&) = delete;
  WorldNode& operator=(const WorldNode&) = delete;

  // Flies the mission to its end (or until stopped). Returns the process exit code.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavcov::world
