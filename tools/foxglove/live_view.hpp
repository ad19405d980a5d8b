#pragma once
// The monitor's live view (`uavcov-monitor --foxglove PORT`): what it records, tick by tick, turned
// into Foxglove messages on a few channels (view_channels()): the scene as foxglove.SceneUpdate
// (the region, each UAV with its heading, footprint and pursuit line, each target coloured by
// whether it is covered, and the partition of the targets: the Voronoi cells (20), or for the
// rollout planner its balanced partition computed from ground truth), and plot channels for
// tau so far, each target's age (time since it was last covered) and the monitor's own links
// (samples received against expected, per topic: received counts arrivals, expected the ticks
// recorded, so in flight it can run ahead by the ticks held unrecorded). JSON messages; times are
// simulated time.
#include "foxglove_server.hpp"
#include "monitor_node.hpp"
#include "types.hpp"

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace uavcov::foxglove {

inline constexpr std::uint32_t kSceneChannel = 1;
inline constexpr std::uint32_t kTauChannel = 2;
inline constexpr std::uint32_t kTargetAgeChannel = 3;
inline constexpr std::uint32_t kLinksChannel = 4;

std::vector<ChannelSpec> view_channels();

struct LiveViewOptions {
  // Wall seconds between two updates: a lockstep run records thousands of ticks a second, more
  // than a viewer draws. The mission's last tick is always sent.
  double min_interval_s = 0.05;
};

class LiveView {
 public:
  explicit LiveView(Publisher& out, LiveViewOptions options = {});

  // Every recorded tick (MonitorConfig::on_tick); publishes when an update is due.
  void on_tick(const nodes::MonitorTick& tick);
  std::uint64_t updates() const { return updates_; }

 private:
  void publish(const nodes::MonitorTick& tick, double time);

  Publisher& out_;
  LiveViewOptions options_;
  std::string mission_id_;
  std::map<TargetId, double> last_covered_;  // s; observation start before the first cover
  std::map<TargetId, bool> covered_;
  std::chrono::steady_clock::time_point last_update_;
  std::uint64_t updates_ = 0;
};

// The Voronoi cell (20) of sites[i] in the region [0, width] x [0, height]: the points no farther
// from it than from any other site, a convex polygon, counter-clockwise. A site that shares its
// position with another gets the cell both share.
std::vector<Vec2> voronoi_cell(const std::vector<Vec2>& sites, std::size_t i, double width,
                               double height);

}  // namespace uavcov::foxglove
