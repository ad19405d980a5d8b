#pragma once
// The monitor node: listens to the bus only. It computes coverage and revisit statistics from
// the world's ground truth and the UAV states the world used, independently of what the UAVs
// claim, tells its progress, and hands its shell the report (the same one `uavcov sim` writes).
#include "bus.hpp"
#include "checkpoint.hpp"
#include "mission_report.hpp"
#include "node.hpp"
#include "trust.hpp"

#include <filesystem>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace uavcov::nodes {

// One tick as the monitor recorded it, for a live view (tools/foxglove): valid during the call.
struct MonitorTick {
  const MissionSample& mission;
  const TerrainSample& terrain;
  const ClockSample& clock;  // with the states the world used
  const TruthSample& truth;
  double tau_so_far = 0.0;   // s
  const std::map<std::string, TopicAccount>& topics;  // received, and expected up to this tick
};

struct MonitorConfig {
  double finish_grace = 3.0;      // s to wait for missing data after the world says finished
  double progress_period = 5.0;   // s between progress lines
  std::string runner = "distributed";  // what the report says ran the mission
  // Where the statistics are written as they go (docs/report.md, "checkpoint.txt"); a monitor
  // restarted with the same file merges with what it holds. Empty: none.
  std::filesystem::path checkpoint;
  double checkpoint_period = 0.5;  // s between commits of the checkpoint (wall time)
  std::function<void(const MonitorTick&)> on_tick = {};  // after each recorded tick, if set
  // In process: the coverage the world counted at a tick for the states given (WorldNode::
  // coverage), which the monitor then records instead of counting it again; null, or unset
  // (a monitor of its own process): the monitor counts it.
  std::function<const TickCoverage*(Tick, const std::vector<UavState>&)> coverage_of = {};
};

class MonitorNode final : public Node {
 public:
  enum class State {
    waiting,    // for a mission and its terrain
    recording,
    finished,   // the mission ended (or a stop signal): the report can be made
  };

  MonitorNode(MonitorConfig config, bus::Bus& bus, const Timebase& time, Log& log);

  void start() override;
  void poll() override;
  double next_poll() const override;
  void stop() override;
  bool done() const override { return state_ == State::finished; }
  // 0 once a report can be made; 1 when no complete tick was received.
  int exit_status() const override;
  std::string state_name() const override;

  State state() const { return state_; }
  const MissionSample* mission() const { return mission_.get(); }
  // The report of what was recorded, closed at the last complete tick; nothing when no tick was
  // complete. `wall_seconds` goes into its counters. Once: it closes the statistics.
  std::optional<MissionReport> report(double wall_seconds);
  // The node's time when it finished (the world's end recorded, or stopped); its time now until
  // then. A recording monitor reports its wall time at this instant, which its replay sees too:
  // the clock of a live one also moves with samples taken after it finished, not replayed.
  double ended_at() const { return ended_at_.value_or(time_.now()); }

 private:
  struct TickClock {
    std::shared_ptr<const ClockSample> clock;
    double seen = 0.0;
  };

  void on_mission(const std::shared_ptr<const MissionSample>& sample, bus::WriterId writer);
  void on_terrain(const std::shared_ptr<const TerrainSample>& sample, bus::WriterId writer);
  void begin_recording();
  void on_clock(const std::shared_ptr<const ClockSample>& clock, bus::WriterId writer);
  void on_truth(const std::shared_ptr<const TruthSample>& truth, bus::WriterId writer);
  void on_state(const std::shared_ptr<const StateSample>& sample);
  void on_belief(const std::shared_ptr<const BeliefSample>& sample);
  // Whether a sample of the clock or truth topics is the mission world's and within the mission.
  bool from_the_world(Tick tick, double time, bus::WriterId writer);
  bool complete(Tick k) const;
  void record(Tick k);
  // One tick into the statistics (recorded now, or replayed from the checkpoint).
  // `coverage`: the tick's, counted already (MonitorConfig::coverage_of), or null.
  void take(Tick k, const std::vector<TargetTruth>& truth, const std::vector<UavState>& states,
            const TickCoverage* coverage = nullptr);
  void resume_from_checkpoint();
  CheckpointSummary summary() const;
  void commit_checkpoint(bool now);
  void advance();
  void progress();
  void check_end();

  MonitorConfig config_;
  bus::Bus& bus_;
  const Timebase& time_;
  Log& log_;

  State state_ = State::waiting;
  std::unique_ptr<bus::Reader> mission_reader_;
  std::unique_ptr<bus::Reader> terrain_reader_;
  std::unique_ptr<bus::Reader> clock_reader_;
  std::unique_ptr<bus::Reader> truth_reader_;
  std::unique_ptr<bus::Reader> state_reader_;
  std::unique_ptr<bus::Reader> belief_reader_;
  std::shared_ptr<const MissionSample> mission_;
  std::shared_ptr<const MissionSample> offered_mission_;
  std::shared_ptr<const TerrainSample> offered_terrain_;
  std::uint32_t mission_from_ = 0;  // the participant of the mission: its world
  std::uint32_t terrain_from_ = 0;
  std::optional<Plausibility> trust_;
  Counts dropped_;                    // the monitor's own
  Counts world_dropped_;              // as the newest clock says
  std::map<UavId, Counts> uav_dropped_;  // as each UAV's newest belief says
  std::map<UavId, Counts> uav_faults_;
  std::optional<CheckpointWriter> checkpoint_;
  double last_commit_ = 0.0;
  Tick uncommitted_ = 0;             // ticks written to the checkpoint since its last commit
  std::optional<Tick> resumed_up_to_;  // the checkpoint's last tick: older ones are not news
  std::uint64_t restarts_ = 0;         // monitors before this one that wrote the checkpoint
  std::shared_ptr<const TerrainSample> terrain_;
  std::optional<MissionRecorder> recorder_;

  // The ticks not recorded yet, in tick order (they come nearly in order: few at a time).
  std::deque<std::pair<Tick, TickClock>> clocks_;
  std::deque<std::pair<Tick, std::shared_ptr<const TruthSample>>> truth_;
  std::optional<Tick> next_tick_;
  double first_clock_seen_ = 0.0;
  Tick last_recorded_ = -1;
  std::optional<Tick> finished_at_;
  double finished_seen_ = 0.0;
  std::optional<double> ended_at_;
  std::uint64_t barrier_timeouts_ = 0;
  std::map<std::string, TopicAccount> topics_;
  TopicAccount& clock_account_ = topics_["clock"];
  TopicAccount& truth_account_ = topics_["target_truth"];
  std::map<UavId, Tick> last_counted_state_;
  std::map<UavId, BeliefSnapshot> newest_links_;  // each UAV's newest snapshot: its receipts
  // Real time: the oldest state tick of each UAV the state reader got. States used before it (a
  // monitor started late replays the clock's history) were written before the reader existed, and
  // are not expected.
  std::map<UavId, Tick> first_heard_;
  double worst_state_age_ = 0.0;
  std::size_t uavs_alive_ = 0;
  double last_progress_ = 0.0;
  Tick progress_tick_ = 0;
};

}  // namespace uavcov::nodes
