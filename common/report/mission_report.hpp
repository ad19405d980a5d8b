#pragma once
// Everything a run reports, and the recorder that computes it tick by tick from ground truth and
// the UAVs' published states. The in-process runner and uavcov-monitor both fill it, so the two
// write the same report for the same run.
#include "link_statistics.hpp"
#include "loss_statistics.hpp"
#include "messages.hpp"
#include "revisit_statistics.hpp"
#include "scenario.hpp"
#include "terrain.hpp"
#include "world_sim.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace uavcov {

struct UavReport {
  UavId id = 0;
  double distance = 0.0;        // flown, m
  double hold_time = 0.0;       // yielding to a teammate (collision rule), s
  double idle_time = 0.0;       // without a pursuit target, s
  int pursuit_switches = 0;
  Tick states = 0;              // states recorded
  std::optional<double> last_state_time;  // s
  bool operator==(const UavReport&) const = default;
};

struct TargetReport {
  TargetRevisitStats truth;     // ground truth
  int occluded_ticks = 0;       // inside some footprint but hidden by the terrain
  TargetRevisitStats claimed;   // from what the UAVs said they observed
  bool operator==(const TargetReport&) const = default;
};

struct TrajectoryRow {
  double time = 0.0;
  bool is_uav = true;
  std::int32_t id = 0;
  Vec3 position = Vec3::Zero();
  double heading = 0.0;  // rad (UAVs)
  double speed = 0.0;    // m/s
  TargetId pursuit = 0;  // UAVs
  UavMode mode = UavMode::idle;
  bool operator==(const TrajectoryRow&) const = default;
};

// Samples received against expected on one topic (the monitor fills it; the in-process runner
// delivers everything).
struct TopicAccount {
  std::int64_t expected = 0;
  std::int64_t received = 0;
  std::int64_t dropped_malformed = 0;
  bool operator==(const TopicAccount&) const = default;
};

// How the mission ended (DESIGN.md: a report says when it was cut short, and by whom).
struct MissionEnd {
  bool complete = true;       // the world flew it to its last tick
  std::string by = "world";   // world (its last tick), world_stopped (early), monitor_stopped
  bool operator==(const MissionEnd&) const = default;
};

// A UAV that left the team (its state stopped coming in the world's clock), and came back or not.
// One absent from the first tick recorded left at the start of the observation.
struct TeamChange {
  UavId uav = 0;
  double left = 0.0;            // s
  std::optional<double> back;   // s; none: it never came back
  bool operator==(const TeamChange&) const = default;
};

// Samples dropped by reason, per receiver ("world", "monitor", "uav<N>"), and what a UAV noticed
// about itself (common/nodes/trust.hpp).
using ReasonCounts = std::map<std::string, std::int64_t>;

struct MissionReport {
  std::string scenario;
  std::string algorithm;
  std::uint64_t seed = 0;
  double duration = 0.0;   // planned, s
  double dt = 0.0;
  std::string runner;      // "in-process" or "distributed"
  double camera_altitude = 0.0;  // Z, m (for the plots' vision circles)
  double camera_fov = 0.0;       // alpha, rad
  double region_width = 0.0;     // m
  double region_height = 0.0;    // m
  double observed_from = 0.0;  // the period the statistics cover, s
  double observed_to = 0.0;
  Tick ticks_recorded = 0;
  std::vector<Tick> ticks_missed;  // ticks with no ground truth (distributed runs)
  double max_revisit = 0.0;        // tau, s
  double max_claimed_revisit = 0.0;
  // (tick, target) moments when the target was inside some UAV's footprint but the terrain hid
  // it from every such UAV: zero whenever (22) holds, counted because (22) may fail.
  std::int64_t occluded_moments = 0;
  std::vector<TargetReport> targets;
  std::vector<UavReport> uavs;
  std::optional<double> min_separation;  // m, absent with one UAV
  // Ticks when some pair of UAVs was closer than d_safe; absent in a folder read back from before
  // the count was kept (it was not counted, which is not zero).
  std::optional<std::int64_t> close_moments;
  std::vector<Visit> visits;
  std::vector<Gap> gaps;
  // Lost targets and searches (UAVs search only when the paths are unknown).
  bool paths_known = true;
  LossSummary loss_summary;
  std::vector<TargetLoss> losses;
  std::vector<TrajectoryRow> trajectories;
  std::map<std::string, TopicAccount> topics;
  // What each directed UAV-to-UAV link delivered, by (from, to), as the receivers measured it
  // up to their last belief snapshot the monitor received.
  std::vector<LinkReport> links;
  // Named *_s: seconds (wall time, ages of data); any other name: a count.
  std::map<std::string, double> counters;
  MissionEnd end;
  std::vector<TeamChange> team_changes;  // in time order
  std::map<std::string, ReasonCounts> dropped;
  std::map<std::string, ReasonCounts> faults;
  bool operator==(const MissionReport&) const = default;
};

struct RecorderOptions {
  // The trajectory rows (trajectories.csv, the plots' tracks): a run that keeps only the
  // statistics, as a sweep without report folders, need not pay for them (an atan2 per UAV and
  // target per tick, and 70 bytes each).
  bool trajectories = true;
};

class MissionRecorder {
 public:
  MissionRecorder(const Scenario& scenario, std::shared_ptr<const Terrain> terrain,
                  Tick first_tick = 0, RecorderOptions options = {});

  // One tick: the ground truth and the UAVs' states whose pose is at this tick. Ticks come in
  // increasing order; missing ones are reported as missed. Allocates nothing per tick but the
  // report's own growth (visits, gaps, trajectory rows).
  void record(Tick tick, const std::vector<TargetTruth>& truth,
              const std::vector<UavState>& states);
  // The same with the tick's coverage already computed by the caller (the in-process world
  // computes it for its cameras), which saves counting it twice.
  // @pre coverage == compute_coverage(camera, terrain, truth, the states' positions).
  void record(Tick tick, const std::vector<TargetTruth>& truth,
              const std::vector<UavState>& states, const TickCoverage& coverage);
  // Closes the statistics at `last_tick` (inclusive).
  MissionReport finish(Tick last_tick, const std::string& runner);

  // tau so far at `tick` (the open gaps count), for live progress.
  double tau_so_far(Tick tick) const { return truth_tracker_.max_revisit_until(scenario_.time_of(tick)); }
  Tick ticks_recorded() const { return ticks_recorded_; }

 private:
  Scenario scenario_;
  std::shared_ptr<const Terrain> terrain_;
  Tick first_tick_;
  Tick next_expected_;
  Tick ticks_recorded_ = 0;
  std::vector<Tick> missed_;
  RevisitTracker truth_tracker_;
  RevisitTracker claim_tracker_;
  LossTracker loss_tracker_;
  // What the sums of a UAV need from its previous state.
  struct Previous {
    double time = 0.0;
    Vec2 position = Vec2::Zero();
    TargetId pursuit = 0;
  };
  struct UavTrack {
    UavReport report;
    std::optional<Previous> previous;
  };
  UavTrack& track_of(UavId uav);

  std::vector<int> occluded_ticks_;
  std::vector<UavTrack> uavs_;  // sorted by id
  std::optional<double> min_separation_;
  std::int64_t close_moments_ = 0;
  std::vector<TrajectoryRow> trajectories_;
  std::map<UavId, bool> present_;  // in the last tick recorded
  bool first_recorded_ = true;
  std::vector<TeamChange> team_changes_;
  bool keep_trajectories_;
  Tick trajectory_every_ = 1;
  // Per-tick scratch, kept so that its capacity carries over from tick to tick.
  std::vector<UavPosition> positions_;
  TickCoverage coverage_;
  std::vector<std::vector<UavId>> claims_;
};

}  // namespace uavcov
