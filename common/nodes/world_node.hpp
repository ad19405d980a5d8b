#pragma once
// The world node (DESIGN.md "Processes"): owns the simulation clock, moves the targets, is every
// UAV's camera, and publishes the mission briefing. The simulation itself is world/world_sim;
// this is the protocol around it: briefing, waiting for the team (and, in lockstep, a monitor),
// the lockstep barrier or the real-time pacing, and the end.
#include "bus.hpp"
#include "node.hpp"
#include "scenario.hpp"
#include "terrain.hpp"
#include "trust.hpp"
#include "world_sim.hpp"

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace uavcov::nodes {

struct WorldConfig {
  Scenario scenario;
  std::shared_ptr<const Terrain> terrain;
  std::string mission_id;          // unique per world start
  TimeMode mode = TimeMode::lockstep;
  double rate = 1.0;               // real time: sim seconds per wall second
  double start_timeout = 60.0;     // s to wait for the roster's UAVs before tick 0
  double monitor_wait = 30.0;      // s to wait for a monitor before tick 0 (lockstep); 0: none
  double barrier_timeout = 1.0;    // s a lockstep tick waits for a UAV before going on without it
};

class WorldNode final : public Node {
 public:
  enum class State {
    waiting_for_team,     // briefing published; the roster's UAVs and their clock readers
    waiting_for_monitor,  // lockstep: a monitor's truth reader, so that it sees tick 0
    flying,
    ending,               // the last clock is out; letting it reach the readers
    finished,
    failed,               // nobody came
  };

  // @throws std::runtime_error when the scenario breaks condition (21) (WorldSim).
  WorldNode(WorldConfig config, bus::Bus& bus, const Timebase& time, Log& log);

  void start() override;
  void poll() override;
  double next_poll() const override;
  void stop() override;
  bool done() const override { return state_ == State::finished || state_ == State::failed; }
  int exit_status() const override;
  std::string state_name() const override;

  State state() const { return state_; }
  const std::string& mission_id() const { return config_.mission_id; }
  // The last tick published (-1 before tick 0).
  Tick tick() const { return tick_; }
  std::int64_t barrier_timeouts() const { return barrier_timeouts_; }
  // The UAVs in the team now (their states come, their liveliness holds), by id.
  std::vector<UavId> live_uavs() const;
  // Every state sample dropped so far, by reason (trust.hpp), malformed ones included: what the
  // clock tells the monitor.
  Counts dropped() const;
  // The coverage the world counted for its cameras at tick `k`, when `states` are the ones it
  // counted it for (their ids and positions); null otherwise. The in-process monitor records it
  // instead of counting the same truth and positions again (compute_coverage, DESIGN.md).
  const TickCoverage* coverage(Tick k, const std::vector<UavState>& states) const;

 private:
  struct UavSlot {
    bool live = false;
    std::deque<std::shared_ptr<const StateSample>> states;  // the recent ones, by tick
    std::optional<Tick> last_relayed;  // tick of the state the last clock carried
    // The last tick whose clock carried this UAV's frame: the next barrier waits for its answer
    // (a UAV that joins during a barrier was sent no frame to answer).
    std::optional<Tick> framed;
    bus::WriterId writer = 0;
    // The last state accepted from the process that holds the id: the reference of the next
    // state's reach (trust.hpp). Another process starts again from the roster's pose.
    std::optional<UavState> accepted;
    std::uint32_t accepted_from = 0;
  };

  void on_state(const std::shared_ptr<const StateSample>& sample, bus::WriterId writer);
  // The sample, or the same with its sightings stripped, when it is plausible; null otherwise
  // (dropped and counted).
  std::shared_ptr<const StateSample> checked(const std::shared_ptr<const StateSample>& sample,
                                             bus::WriterId writer, UavSlot& slot);
  void on_lost(bus::WriterId writer);
  void check_start();
  void fly();
  void advance_lockstep();
  void publish_tick(Tick k, bool finished);
  void states_for(Tick tick, std::vector<UavState>& out);
  bool owes_answer(const UavSlot& slot, Tick tick) const;
  std::size_t live_count() const;
  void end();

  WorldConfig config_;
  bus::Bus& bus_;
  const Timebase& time_;
  Log& log_;
  WorldSim sim_;
  MissionSample briefing_;
  std::unique_ptr<bus::Writer<MissionSample>> mission_writer_;
  std::unique_ptr<bus::Writer<TerrainSample>> terrain_writer_;
  std::unique_ptr<bus::Writer<ClockSample>> clock_writer_;
  std::unique_ptr<bus::Writer<TruthSample>> truth_writer_;
  std::unique_ptr<bus::Reader> state_reader_;

  State state_ = State::waiting_for_team;
  std::map<UavId, UavSlot> uavs_;
  Tick tick_ = -1;
  Tick last_tick_ = 0;
  double phase_since_ = 0.0;    // when the current wait (team, monitor, barrier) began
  double flying_since_ = 0.0;
  std::int64_t barrier_timeouts_ = 0;
  bool monitor_wait_told_ = false;
  Plausibility trust_;
  WriterBinding binding_;
  FrameLog sent_frames_;  // what the camera told each UAV: its states' sightings are checked
  // publish_tick's, kept for their buffers (the frames and the truth go out in loaned samples).
  std::vector<UavPosition> positions_;
  TickCoverage coverage_;
  Tick coverage_tick_ = -1;  // the tick of coverage_ and positions_
  Counts dropped_;
};

}  // namespace uavcov::nodes
