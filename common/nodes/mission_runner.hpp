#pragma once
// The in-process runner: the world, UAV and monitor nodes in one process on the in-memory bus,
// driven by a manual clock. It is the same protocol code as the distributed run (each node its
// own process on DDS), so a lockstep `uavcov run` and `uavcov sim` write the same bytes; it is
// the engine of sweeps and the oracle of the determinism test.
#include "memory_bus.hpp"
#include "mission_report.hpp"
#include "node.hpp"
#include "scenario.hpp"
#include "terrain.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace uavcov {

struct InProcessOptions {
  // The monitor records the coverage the world counted for its cameras at each tick (the same
  // function of the same truth and positions: WorldNode::coverage checks they are) instead of
  // counting it again; false: it counts every tick itself, as a monitor of its own process does.
  bool shared_coverage = true;
};

// @throws std::runtime_error when the mission cannot fly (condition (21)) or does not end.
MissionReport run_in_process(const Scenario& scenario, std::shared_ptr<const Terrain> terrain,
                             InProcessOptions options = {});

namespace nodes {

// Drives nodes on a MemoryBus with a manual clock, as their shells would: delivers what was
// written, polls the nodes whose time has come, and moves the clock on to the next deadline only
// when nothing else is left to do, so that no timeout fires while there is work.
class Stepper {
 public:
  // `seconds_per_sample` moves the clock on by that much for every sample delivered, as a
  // transport's latency would: a protocol test needs time to pass while a mission flies (a lost
  // UAV's lease lapses, a world's silence is noticed); the in-process runner passes none.
  Stepper(bus::MemoryBus& bus, ManualTimebase& time, double seconds_per_sample = 0.0)
      : bus_(bus), time_(time), seconds_per_sample_(seconds_per_sample) {}

  // Runs until `until()` holds, every node is done, or the next deadline lies beyond `deadline`
  // (Timebase seconds). Returns whether it stopped for `until()` or for every node done. With
  // `until`, it is asked after every sample delivered (a test can stop a mission anywhere).
  bool run(const std::vector<Node*>& nodes, double deadline,
           const std::function<bool()>& until = {});

 private:
  bus::MemoryBus& bus_;
  ManualTimebase& time_;
  double seconds_per_sample_;
};

}  // namespace nodes
}  // namespace uavcov
