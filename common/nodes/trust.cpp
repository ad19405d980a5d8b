#include "trust.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov::nodes {

namespace {

// Rounding of times and distances that crossed the wire as doubles: they arrive exactly, so this
// only absorbs the arithmetic of the checks themselves.
constexpr double kRelativeSlack = 1e-9;
constexpr double kDistanceSlack = 1e-6;  // m

bool same_time(double a, double b) {
  return std::abs(a - b) <= kRelativeSlack * std::max(1.0, std::abs(b));
}

}  // namespace

void assign_pose(UavState& to, const UavState& from) {
  // Every field but `observed`: one added to UavState must be added here too.
  static_assert(sizeof(void*) != 8 || sizeof(UavState) == 160,
                "UavState changed: copy its new fields in assign_pose");
  to.uav = from.uav;
  to.tick = from.tick;
  to.time = from.time;
  to.position = from.position;
  to.heading = from.heading;
  to.speed = from.speed;
  to.turn_rate = from.turn_rate;
  to.pursuit = from.pursuit;
  to.pursuit_since = from.pursuit_since;
  to.mode = from.mode;
  to.observed.clear();
  to.partition = from.partition;
  to.sequence = from.sequence;
}

void add_counts(Counts& into, const Counts& more) {
  for (const auto& [why, n] : more) into[why] += n;
}

Plausibility::Plausibility(const Mission& mission)
    : mission_(&mission), last_tick_(mission.scenario.tick_count()) {
  const Scenario& s = mission.scenario;
  vmax_ = s.uav.vmax;
  // A UAV turning at its tightest (radius vmax / umax) may leave the region by a few radii
  // before it is back; a forged pose is usually far beyond that, or unreachable anyway.
  margin_ = std::max(0.25 * std::max(s.region.width, s.region.height), 4.0 * vmax_ / s.uav.umax);
  // Targets move slower than vmax (the loader's rule), their speed varying by less than itself;
  // the camera adds up to epsilon.
  max_target_speed_ = 2.0 * vmax_ + s.estimation.speed_error + kDistanceSlack;
}

const char* Plausibility::tick_and_time(Tick tick, double time, Tick latest) const {
  const Scenario& s = mission_->scenario;
  if (tick < 0 || tick > last_tick_ || !std::isfinite(time) || time < 0.0 ||
      time > s.duration * (1.0 + kRelativeSlack)) {
    return reason::kOutsideMission;
  }
  if (tick > latest) return reason::kTickAhead;
  if (!same_time(time, s.time_of(tick))) return reason::kTimeNotTick;
  return nullptr;
}

bool Plausibility::in_region(const Vec2& p) const {
  const RegionSpec& r = mission_->scenario.region;
  return p.x() >= -margin_ && p.x() <= r.width + margin_ && p.y() >= -margin_ &&
         p.y() <= r.height + margin_;
}

bool Plausibility::reachable(const Vec2& from, double t_from, const Vec2& to, double t_to) const {
  const double flown = (to - from).norm();
  const double most = vmax_ * std::abs(t_to - t_from) * (1.0 + kRelativeSlack) + kDistanceSlack;
  return flown <= most;
}

const char* Plausibility::state(const UavState& s, const UavState* previous, Tick latest) const {
  if (const char* why = tick_and_time(s.tick, s.time, latest)) return why;
  if (!in_region(s.position)) return reason::kOutsideRegion;
  if (previous != nullptr) {
    if (s.tick < previous->tick) return reason::kTickBehind;
    if (!reachable(previous->position, previous->time, s.position, s.time)) {
      return reason::kBeyondReach;
    }
    return nullptr;
  }
  const auto& roster = mission_->scenario.uavs;
  const auto spec = std::find_if(roster.begin(), roster.end(),
                                 [&](const UavSpec& u) { return u.id == s.uav; });
  if (spec == roster.end()) return reason::kOutsideRoster;
  if (!reachable(spec->position, 0.0, s.position, s.time)) return reason::kBeyondReach;
  return nullptr;
}

const char* Plausibility::belief(const BeliefSnapshot& b, double latest_time) const {
  const Scenario& s = mission_->scenario;
  if (!std::isfinite(b.time) || b.time < 0.0 || b.time > s.duration * (1.0 + kRelativeSlack)) {
    return reason::kOutsideMission;
  }
  if (b.time > latest_time) return reason::kBeliefAhead;
  const auto in_roster = [&](UavId id) {
    return std::any_of(s.uavs.begin(), s.uavs.end(), [id](const UavSpec& u) { return u.id == id; });
  };
  for (const TargetBeliefEntry& e : b.targets) {
    const Observation& m = e.measurement;
    const double newest = b.time * (1.0 + kRelativeSlack) + kRelativeSlack;
    if (!(m.time >= 0.0) || m.time > newest || !(e.last_seen >= 0.0) || e.last_seen > newest) {
      return reason::kBeliefAhead;
    }
    if (!in_region(m.position) || !(m.velocity.norm() <= max_target_speed_) ||
        (e.observer != 0 && !in_roster(e.observer))) {
      return reason::kBeliefImplausible;
    }
  }
  return nullptr;
}

void FrameLog::add(const CameraFrame& frame) {
  auto& kept = frames_[frame.uav];
  if (!kept.empty() && kept.back().first >= frame.tick) {
    // A frame of a tick already kept (a clock resent) changes nothing; an older one is stale.
    return;
  }
  // The frames that fall out of the window go first, so that the newest takes over the buffer
  // of the last of them (a frame a tick, its copy would otherwise allocate every tick).
  std::vector<Observation> seen;
  while (!kept.empty() && kept.front().first <= frame.tick - kFramesKept) {
    seen = std::move(kept.front().second);
    kept.pop_front();
  }
  seen.assign(frame.seen.begin(), frame.seen.end());
  kept.emplace_back(frame.tick, std::move(seen));
}

void FrameLog::add(const ClockSample& clock) {
  for (const CameraFrame& f : clock.frames) add(f);
}

FrameLog::Verdict FrameLog::check(UavId uav, Tick state_tick,
                                  const std::vector<Observation>& seen) const {
  if (seen.empty()) return Verdict::verified;
  const Tick frame_tick = state_tick - 1;
  const auto it = frames_.find(uav);
  if (it == frames_.end() || it->second.empty() || frame_tick > it->second.back().first) {
    return Verdict::later;
  }
  if (frame_tick < it->second.front().first) return Verdict::earlier;
  // From the newest (nearly always the one: a state answers the latest frame); ticks ascend.
  for (auto kept = it->second.rbegin(); kept != it->second.rend() && kept->first >= frame_tick;
       ++kept) {
    if (kept->first == frame_tick) {
      return kept->second == seen ? Verdict::verified : Verdict::mismatch;
    }
  }
  return Verdict::mismatch;
}

bool WriterBinding::accept(UavId id, bus::WriterId writer) {
  const std::uint32_t participant = bus::participant_of(writer);
  const auto [it, fresh] = holders_.try_emplace(id, writer);
  if (fresh) return true;
  if (bus::participant_of(it->second) == participant) {
    it->second = writer;
    return true;
  }
  return false;
}

void WriterBinding::release(bus::WriterId writer) {
  const std::uint32_t participant = bus::participant_of(writer);
  for (auto it = holders_.begin(); it != holders_.end();) {
    it = bus::participant_of(it->second) == participant ? holders_.erase(it) : std::next(it);
  }
}

std::optional<bus::WriterId> WriterBinding::holder(UavId id) const {
  const auto it = holders_.find(id);
  if (it == holders_.end()) return std::nullopt;
  return it->second;
}

Tick tick_window(const MissionSample& mission) {
  if (mission.mode == TimeMode::lockstep) return kTickWindow;
  const double ticks = kRealtimeLag * mission.rate / mission.mission.scenario.dt;
  return std::max<Tick>(kTickWindow, static_cast<Tick>(std::ceil(ticks)));
}

bus::ReaderOptions reader_options(const MissionSample& mission) {
  const Scenario& s = mission.mission.scenario;
  const auto roster = static_cast<std::int32_t>(s.uavs.size());
  const auto targets = static_cast<std::int32_t>(s.targets.size());
  bus::ReaderOptions options;
  options.mode = mission.mode;
  // As many strangers again as the roster, and at least 16: a reader never refuses a roster
  // UAV's sample for lack of room while strangers' instances wait to be taken (a taken, empty
  // instance is reused).
  options.uavs = roster + std::max<std::int32_t>(16, roster);
  options.targets = targets + std::max<std::int32_t>(16, targets);
  options.mission = &mission.mission;
  options.states = s.comm.radio;
  return options;
}

}  // namespace uavcov::nodes
