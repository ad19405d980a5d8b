#include "mission_runner.hpp"

#include "monitor_node.hpp"
#include "uav_node.hpp"
#include "world_node.hpp"

#include <algorithm>
#include <stdexcept>

namespace uavcov {

namespace nodes {

bool Stepper::run(const std::vector<Node*>& nodes, double deadline,
                  const std::function<bool()>& until) {
  const auto all_done = [&] {
    return std::all_of(nodes.begin(), nodes.end(), [](const Node* n) { return n->done(); });
  };
  const bool one_by_one = until || seconds_per_sample_ > 0.0;
  std::vector<double> due(nodes.size());
  for (;;) {
    std::size_t work = one_by_one ? bus_.deliver(1) : bus_.deliver();
    if (work > 0 && seconds_per_sample_ > 0.0) {
      time_.advance_to(time_.now() + seconds_per_sample_ * static_cast<double>(work));
    }
    for (Node* n : nodes) {
      if (!n->done() && n->next_poll() <= time_.now()) {
        n->poll();
        ++work;
      }
    }
    if ((until && until()) || all_done()) return true;
    if (work > 0) continue;
    // Nothing left to do now: on to the next deadline, and every node whose deadline it was is
    // polled then, as its shell would wake it (a node may name a deadline relative to now).
    double next = kNever;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      due[i] = nodes[i]->done() ? kNever : nodes[i]->next_poll();
      next = std::min(next, due[i]);
    }
    if (!(next <= deadline)) return false;
    time_.advance_to(next);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (due[i] <= next && !nodes[i]->done()) nodes[i]->poll();
    }
  }
}

}  // namespace nodes

MissionReport run_in_process(const Scenario& scenario, std::shared_ptr<const Terrain> terrain,
                             InProcessOptions options) {
  nodes::ManualTimebase time;
  bus::MemoryBus bus(time);
  nodes::NullLog log;

  const auto monitor_bus = bus.join("monitor");
  nodes::MonitorConfig monitor_config;
  monitor_config.runner = "in-process";
  // The world counts each tick's coverage for its cameras; the monitor records that count rather
  // than making it again from the same truth and positions (WorldNode::coverage checks they are).
  const nodes::WorldNode* world_node = nullptr;
  if (options.shared_coverage) {
    monitor_config.coverage_of = [&world_node](Tick k, const std::vector<UavState>& states) {
      return world_node != nullptr ? world_node->coverage(k, states) : nullptr;
    };
  }
  nodes::MonitorNode monitor(monitor_config, *monitor_bus, time, log);

  std::vector<UavId> ids;
  for (const UavSpec& u : scenario.uavs) ids.push_back(u.id);
  std::sort(ids.begin(), ids.end());
  std::vector<std::unique_ptr<bus::Bus>> uav_buses;
  std::vector<std::unique_ptr<nodes::UavNode>> uavs;
  for (const UavId id : ids) {
    uav_buses.push_back(bus.join("uav" + std::to_string(id)));
    nodes::UavConfig config;
    config.id = id;
    config.identity_check = 0.0;  // the roster's ids are unique
    config.session = static_cast<std::uint64_t>(id);
    uavs.push_back(std::make_unique<nodes::UavNode>(config, *uav_buses.back(), time, log));
  }

  const auto world_bus = bus.join("world");
  nodes::WorldConfig config;
  config.scenario = scenario;
  config.terrain = std::move(terrain);
  config.mission_id = "in-process";
  nodes::WorldNode world(std::move(config), *world_bus, time, log);
  world_node = &world;

  std::vector<nodes::Node*> all = {&monitor};
  for (const auto& u : uavs) all.push_back(u.get());
  all.push_back(&world);
  for (nodes::Node* n : all) n->start();
  // Every wait of the protocol is bounded (start-up, barrier): a mission that is not over long
  // after its last deadline is a bug, not a slow machine.
  const double bound = 10.0 * (scenario.duration + 120.0);
  nodes::Stepper(bus, time).run(all, bound);
  if (!world.done() || !monitor.done()) {
    throw std::runtime_error("the in-process mission did not end (world " + world.state_name() +
                             ", monitor " + monitor.state_name() + ")");
  }
  if (world.exit_status() != 0) throw std::runtime_error("the in-process world failed");
  auto report = monitor.report(0.0);
  if (!report) throw std::runtime_error("the in-process monitor recorded no tick");
  return std::move(*report);
}

}  // namespace uavcov
