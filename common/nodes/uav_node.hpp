#pragma once
// The UAV node: one vehicle of the team. It needs only its id: the mission reaches it on the
// durable mission topic. Its decisions are navigation/uav_agent; this is the protocol around
// them: being briefed, refusing an id another process flies, answering the clock, joining a
// mission in flight, noticing teammates and the world come and go, and the end.
#include "bus.hpp"
#include "node.hpp"
#include "team_inbox.hpp"
#include "trust.hpp"
#include "uav_agent.hpp"

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

namespace uavcov::nodes {

struct UavConfig {
  UavId id = 0;
  AgentOptions agent;
  double world_timeout = 2.0;   // s without a clock before holding (real time)
  double identity_check = 1.0;  // s spent looking for another process with the same id; 0: none
  std::uint64_t session = 0;    // random per process: tells it from another with the same id
};

// Ticks between two belief snapshots of a UAV (DESIGN.md "team belief": periodic, every second).
Tick snapshot_interval(const Scenario& scenario);

class UavNode final : public Node {
 public:
  enum class State {
    waiting,      // for the mission
    checking_id,  // briefed; looking for another process that flies our id
    briefed,      // our first state is out; no frame of ours yet
    joining,      // lockstep, joined in flight: reading the teammates' snapshots first
    flying,
    holding,      // real time: no clock for a while; holding our pose until the world is back
    finishing,    // the mission's last clock came (or a stop signal): our last state goes out
    finished,
    failed,       // our id is taken, we are not in the roster, or a new mission leaves us out
  };

  UavNode(UavConfig config, bus::Bus& bus, const Timebase& time, Log& log);

  void start() override;
  void poll() override;
  double next_poll() const override;
  void stop() override;
  bool done() const override { return state_ == State::finished || state_ == State::failed; }
  int exit_status() const override { return exit_status_; }
  std::string state_name() const override;

  State state() const { return state_; }
  // The mission being flown (null while waiting).
  const MissionSample* mission() const { return mission_.get(); }
  const UavAgent* agent() const { return agent_ ? &*agent_ : nullptr; }
  // What the UAV received from whom so far (null before it is briefed).
  const TeamInbox* inbox() const { return inbox_ ? &*inbox_ : nullptr; }
  // Teammates the UAV hears directly (real time), by id.
  std::vector<UavId> teammates() const;
  // Whether the mission's last clock came (not only a stop signal).
  bool flew_to_the_end() const { return last_clock_came_; }
  // Samples dropped so far, by reason (trust.hpp), malformed ones included; and what the UAV
  // noticed about itself (another writer with its id). Its belief snapshots carry both.
  Counts dropped() const;
  const Counts& faults() const { return faults_; }

 private:
  struct Teammate {
    UavState latest;  // its pose; sightings wait in `sightings` until checked
    bus::WriterId writer = 0;
    double heard = 0.0;
    // Sightings its states carried, by state tick, until the frame they claim has come in a
    // clock of ours (real time: a teammate's state can overtake our clock).
    std::deque<std::pair<Tick, std::vector<Observation>>> sightings;
  };

  void on_mission(const std::shared_ptr<const MissionSample>& sample, bus::WriterId writer);
  void on_clock(const std::shared_ptr<const ClockSample>& clock, bus::WriterId writer);
  void on_state(const std::shared_ptr<const StateSample>& sample, bus::WriterId writer);
  void on_lost(bus::WriterId writer);
  void on_belief(const std::shared_ptr<const BeliefSample>& sample, bus::WriterId writer);
  // Whether the state was plausible (taken, or older than one taken).
  bool take_teammate(const StateSample& sample, bus::WriterId writer);
  // The teammates' latest poses with the sightings that checked out against our frames.
  std::vector<UavState> heard_team();
  // Lockstep: the clock relays a state under our id that we never wrote.
  void check_own_relay(const ClockSample& clock);
  void raise_id_fault(const std::string& detail);
  // The newest tick of our mission's clock that we have seen (0 before the first).
  Tick clock_tick() const { return newest_clock_tick_ < 0 ? 0 : newest_clock_tick_; }

  bool brief(const std::shared_ptr<const MissionSample>& sample);
  void make_readers();
  void go_live();
  void check_id();
  void step(const ClockSample& clock, const CameraFrame& frame);
  void publish(const UavState& state);
  void keep_alive();
  void brief_late_joiner();
  void forget_teammate(UavId id, const std::string& why);
  void watch_teammates();
  void watch_world();
  void announce_if_left_out();
  void fail(int status, const std::string& why);
  bool lockstep() const { return mission_->mode == TimeMode::lockstep; }

  UavConfig config_;
  bus::Bus& bus_;
  const Timebase& time_;
  Log& log_;

  State state_ = State::waiting;
  int exit_status_ = 0;
  std::shared_ptr<const MissionSample> mission_;
  std::uint32_t mission_from_ = 0;  // the participant that published it: its world
  std::optional<Plausibility> trust_;
  WriterBinding binding_;     // teammates' ids to their processes (real time)
  FrameLog frames_;           // real time: every UAV's frames from our clocks
  // Our latest poses, to check what the clock relays: a ring of the last kFramesKept (a deque of
  // whole states took a new block every few ticks), the newest at published_newest_.
  struct OwnPose {
    Tick tick = 0;
    Vec2 position;
    Vec2 heading;
  };
  std::vector<OwnPose> published_;
  std::size_t published_newest_ = 0;
  Tick newest_clock_tick_ = -1;
  Counts dropped_;
  Counts faults_;
  std::optional<UavAgent> agent_;
  std::optional<TeamInbox> inbox_;  // the link model and the measured delivery
  std::uint64_t sequence_ = 0;       // of the newest state written
  Tick sequenced_tick_ = -1;         // its tick
  std::unique_ptr<bus::Reader> mission_reader_;
  std::unique_ptr<bus::Reader> clock_reader_;
  std::unique_ptr<bus::Reader> state_reader_;   // real time, and the duplicate-id check
  std::unique_ptr<bus::Reader> belief_reader_;  // real time, and a late joiner's briefing
  std::unique_ptr<bus::Writer<StateSample>> state_writer_;
  std::unique_ptr<bus::Writer<BeliefSample>> belief_writer_;

  // The duplicate-id check: it ends once the matched writers stayed the same for a moment and
  // each of them was heard (its durable state can come well after the match on a loaded host).
  double check_since_ = 0.0;
  std::int32_t check_matched_ = -1;
  double check_stable_since_ = 0.0;
  std::set<bus::WriterId> check_heard_;

  Tick last_stepped_ = -1;
  std::deque<std::shared_ptr<const ClockSample>> pending_;  // a late joiner's, until briefed
  double joining_since_ = 0.0;
  std::shared_ptr<const ClockSample> newest_;               // real time: not stepped yet
  std::vector<BeliefSnapshot> snapshots_;                   // received, not merged yet
  std::map<UavId, Teammate> team_;                          // real time: heard directly
  std::set<std::uint64_t> foreign_sessions_;                // others seen flying our id

  std::optional<double> last_clock_;   // when the last clock of our mission came
  bool last_clock_came_ = false;
  std::optional<double> left_out_since_;
  double last_announce_ = 0.0;
  double last_write_ = 0.0;   // a state or an assertion of liveliness
  double last_state_ = 0.0;
};

}  // namespace uavcov::nodes
