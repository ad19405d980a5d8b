#pragma once
// What a receiver trusts (DESIGN.md "Topics"): nothing a participant with a valid certificate can
// still lie about. These are the protocol's plausibility rules, shared by the world, the UAVs and
// the monitor on either bus: a tick far from the receiver's own clock, a time that is not its
// tick's or lies outside the mission, a pose outside the region or beyond what vmax allows since
// the same writer's previous one, a sighting the world's camera did not make, an id outside the
// roster or held by another writer, a clock not written by the mission's own world. A sample that
// breaks one is dropped and counted under the reason below, and never displaces true data.
// docs/security.md ("Threat model") says what a valid participant can still do.
#include "bus.hpp"
#include "messages.hpp"
#include "mission.hpp"
#include "samples.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace uavcov::nodes {

// Samples dropped, by reason (the phrases below, or the wire's own for malformed samples).
using Counts = std::map<std::string, std::int64_t>;

// Adds every count of `more` to `into`.
void add_counts(Counts& into, const Counts& more);

namespace reason {
inline constexpr const char* kOutsideRoster = "id outside the roster";
inline constexpr const char* kAnotherWriter = "id held by another writer";
inline constexpr const char* kOtherMission = "of another mission";
inline constexpr const char* kForeignWorld = "not from the mission's world";
inline constexpr const char* kTickAhead = "tick ahead of the receiver's clock";
inline constexpr const char* kTickBehind = "tick older than its writer's last";
inline constexpr const char* kOutsideMission = "tick or time outside the mission";
inline constexpr const char* kTimeNotTick = "time not its tick's";
inline constexpr const char* kOutsideRegion = "pose outside the region";
inline constexpr const char* kBeyondReach = "pose beyond reach at vmax";
inline constexpr const char* kNotFramed = "sightings the camera did not make";
inline constexpr const char* kUnverifiable = "sightings of a frame not received";
inline constexpr const char* kBeliefAhead = "belief entry from the future";
inline constexpr const char* kBeliefImplausible = "belief entry implausible";
inline constexpr const char* kMalformed = "malformed";
}  // namespace reason

namespace fault {
// A UAV saw another writer publish its id (real time), or the world relay a state of its id that
// it never wrote (lockstep).
inline constexpr const char* kIdInUse = "another writer publishes this UAV's id";
}  // namespace fault

// `from` without its sightings into `to`, whose buffers are reused: the poses a receiver keeps
// (the reference of the next state's reach, a teammate's newest) without a copy of the
// sightings, which travel on their own.
void assign_pose(UavState& to, const UavState& from);

// Ticks a receiver accepts ahead of its own clock: a teammate's clock may run ahead of ours by
// the samples in flight. (The world takes a UAV's state at most one tick ahead.)
inline constexpr Tick kTickWindow = bus::kLockstepWindow;
// Real time: wall seconds a receiver may lag its teammates (descheduled on a loaded machine, its
// clock samples taken after their states). 32 ticks are 0.16 s at rate 20; at 50 % loss in
// net_loss-team4-50 such lags dropped whole links as "from the future".
inline constexpr double kRealtimeLag = 2.0;

// How far ahead of its own clock a receiver of this mission accepts a tick.
Tick tick_window(const MissionSample& mission);
// Frames and published states kept to check sightings and relayed states against.
inline constexpr Tick kFramesKept = 2 * bus::kLockstepWindow;

// The mission-wide bounds that samples are checked against.
class Plausibility {
 public:
  explicit Plausibility(const Mission& mission);

  const Mission& mission() const { return *mission_; }
  Tick last_tick() const { return last_tick_; }
  // How far outside the region a pose may be (the guidance turns at vmax / umax), m.
  double margin() const { return margin_; }

  // A tick and its time: within the mission, the time exactly the tick's, and the tick at most
  // `latest` (the receiver's clock plus what it allows ahead). Null when plausible.
  const char* tick_and_time(Tick tick, double time, Tick latest) const;
  bool in_region(const Vec2& p) const;
  // Whether a vehicle at `from` at time `t_from` can be at `to` at `t_to` flying at vmax.
  bool reachable(const Vec2& from, double t_from, const Vec2& to, double t_to) const;
  // A UAV's state (its pose only; sightings are the FrameLog's): tick and time, region, and reach
  // from `previous` (this writer's last accepted state), or from the roster's pose at time 0 for
  // a writer's first. Null when plausible.
  const char* state(const UavState& s, const UavState* previous, Tick latest) const;
  // A teammate's belief snapshot: every entry seen no later than `latest_time` and its snapshot,
  // inside the region, at a plausible speed, by a roster UAV (or the briefing).
  const char* belief(const BeliefSnapshot& b, double latest_time) const;

 private:
  const Mission* mission_;
  Tick last_tick_;
  double margin_;
  double vmax_;
  double max_target_speed_;
};

// What the world's camera said each UAV saw, from the frames a receiver got (the world keeps its
// own): a UAV's state at tick k + 1 carries exactly the sightings of its frame k.
class FrameLog {
 public:
  enum class Verdict {
    verified,  // exactly the frame's sightings
    mismatch,  // not what the frame said, or no such frame among those kept
    later,     // a frame newer than any kept for that UAV (not received yet, or never made)
    earlier,   // a frame older than those kept
  };

  void add(const CameraFrame& frame);
  void add(const ClockSample& clock);
  // Whether the sightings a state of `uav` at `state_tick` carries are those of its frame.
  // Empty sightings are always verified (a state answering no frame carries none).
  Verdict check(UavId uav, Tick state_tick, const std::vector<Observation>& seen) const;
  void clear() { frames_.clear(); }

 private:
  std::map<UavId, std::deque<std::pair<Tick, std::vector<Observation>>>> frames_;
};

// A keyed topic's writers as a receiver binds them: the first writer heard for an id holds it
// until it is lost, and a second writer with the same id is dropped meanwhile.
class WriterBinding {
 public:
  // Whether `writer` may write for `id` now (binding it when the id is free).
  bool accept(UavId id, bus::WriterId writer);
  // The writer is gone: its ids are free again.
  void release(bus::WriterId writer);
  std::optional<bus::WriterId> holder(UavId id) const;

 private:
  std::map<UavId, bus::WriterId> holders_;
};

// The options of a node's readers for a mission: its roster and targets, with headroom in the
// instance limits for samples of strangers (ids outside the roster, a restarted process), which
// the receiver drops and counts, so that they never take a slot a roster UAV needs.
bus::ReaderOptions reader_options(const MissionSample& mission);

}  // namespace uavcov::nodes
