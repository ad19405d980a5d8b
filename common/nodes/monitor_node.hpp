#pragma once
// The monitor node: listens to the bus only. It computes coverage and revisit statistics from
// the world's ground truth and the UAV states the world used, independently of what the UAVs
// claim, tells its progress, and hands its shell the report (the same one `uavcov sim` writes).
#include "bus.hpp"
#include "mission_report.hpp"
#include "node.hpp"

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace uavcov::nodes {

struct MonitorConfig {
  double finish_grace = 3.0;      // s to wait for missing data after the world says finished
  double progress_period = 5.0;   // s between progress lines
  std::string runner = "distributed";  // what the report says ran the mission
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

 private:
  struct TickClock {
    std::shared_ptr<const ClockSample> clock;
    double seen = 0.0;
  };

  void on_mission(const std::shared_ptr<const MissionSample>& sample);
  void on_terrain(const std::shared_ptr<const TerrainSample>& sample);
  void begin_recording();
  void on_clock(const std::shared_ptr<const ClockSample>& clock);
  void on_truth(const std::shared_ptr<const TruthSample>& truth);
  void on_state(const std::shared_ptr<const StateSample>& sample);
  void on_belief(const std::shared_ptr<const BeliefSample>& sample);
  bool complete(Tick k) const;
  void record(Tick k);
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
  std::uint64_t barrier_timeouts_ = 0;
  std::map<std::string, TopicAccount> topics_;
  TopicAccount& clock_account_ = topics_["clock"];
  TopicAccount& truth_account_ = topics_["target_truth"];
  std::map<UavId, Tick> last_counted_state_;
  double worst_state_age_ = 0.0;
  std::size_t uavs_alive_ = 0;
  double last_progress_ = 0.0;
  Tick progress_tick_ = 0;
};

}  // namespace uavcov::nodes
