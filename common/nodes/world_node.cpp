#include "world_node.hpp"

#include "briefing.hpp"
#include "exit_status.hpp"

#include <algorithm>
#include <cstdio>

namespace uavcov::nodes {

namespace {

// How often the start-up conditions (readers matched) are looked at; matching is no sample.
constexpr double kStartPollPeriod = 0.05;
// Recent states kept per UAV: a barrier timeout relays the sightings of those it skipped.
constexpr std::size_t kStatesKept = 16;
// The end: how long the last clock may take to reach its readers.
constexpr double kFlushSeconds = 3.0;

}  // namespace

WorldNode::WorldNode(WorldConfig config, bus::Bus& bus, const Timebase& time, Log& log)
    : config_(std::move(config)),
      bus_(bus),
      time_(time),
      log_(log),
      sim_(config_.scenario, config_.terrain),
      briefing_{config_.mission_id, config_.mode, config_.rate,
                as_briefed(make_mission(config_.scenario), config_.mission_id)},
      trust_(briefing_.mission) {
  last_tick_ = config_.scenario.tick_count();
  for (const UavSpec& u : config_.scenario.uavs) uavs_[u.id];
}

void WorldNode::start() {
  mission_writer_ = bus_.mission_writer();
  terrain_writer_ = bus_.terrain_writer();
  clock_writer_ = bus_.clock_writer(config_.mode);
  truth_writer_ = bus_.truth_writer(config_.mode);
  mission_writer_->write(briefing_);
  terrain_writer_->write(
      TerrainSample{config_.mission_id, config_.scenario.terrain.kind, config_.terrain});
  bus::ReaderOptions options = reader_options(briefing_);
  // Lockstep: each state is taken on the transport's thread as it arrives, and only the one that
  // completes the barrier wakes the main thread (its clock may wait for a slow reader, so the
  // DDS bus makes that write there), instead of every UAV's state waking it.
  options.on_arrival = config_.mode == TimeMode::lockstep;
  state_reader_ = bus_.read_states(
      options, [this](const auto& s, bus::WriterId w) { on_state(s, w); },
      [this](bus::WriterId w) { on_lost(w); });
  std::string roster;
  for (const auto& [id, slot] : uavs_) roster += (roster.empty() ? "" : ", ") + std::to_string(id);
  log_.info("mission " + config_.mission_id + ": waiting for UAVs " + roster + " (up to " +
            std::to_string(static_cast<int>(config_.start_timeout)) + " s)");
  phase_since_ = time_.now();
  check_start();
}

std::size_t WorldNode::live_count() const {
  return static_cast<std::size_t>(std::count_if(
      uavs_.begin(), uavs_.end(), [](const auto& entry) { return entry.second.live; }));
}

std::vector<UavId> WorldNode::live_uavs() const {
  std::vector<UavId> ids;
  for (const auto& [id, slot] : uavs_) {
    if (slot.live) ids.push_back(id);
  }
  return ids;
}

Counts WorldNode::dropped() const {
  Counts all = dropped_;
  if (state_reader_) {
    for (const auto& [why, n] : state_reader_->dropped()) {
      all[std::string(reason::kMalformed) + ": " + why] += n;
    }
  }
  return all;
}

const TickCoverage* WorldNode::coverage(Tick k, const std::vector<UavState>& states) const {
  if (k != coverage_tick_ || states.size() != positions_.size()) return nullptr;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].uav != positions_[i].uav || states[i].position != positions_[i].position) {
      return nullptr;
    }
  }
  return &coverage_;
}

std::shared_ptr<const StateSample> WorldNode::checked(
    const std::shared_ptr<const StateSample>& sample, bus::WriterId writer, UavSlot& slot) {
  const UavState& s = sample->state;
  const std::uint32_t from = bus::participant_of(writer);
  if (slot.accepted && slot.accepted_from != from) slot.accepted.reset();
  // A UAV answers tick k with its state of tick k + 1; before tick 0 it has only its tick-0 one.
  const Tick latest = std::max<Tick>(tick_, 0) + 1;
  if (const char* why = trust_.state(s, slot.accepted ? &*slot.accepted : nullptr, latest)) {
    ++dropped_[why];
    return nullptr;
  }
  std::shared_ptr<const StateSample> result = sample;
  switch (sent_frames_.check(s.uav, s.tick, s.observed)) {
    case FrameLog::Verdict::verified:
      break;
    case FrameLog::Verdict::earlier: {
      // A frame too old to check (a UAV announcing its state after a long cut): the pose stands,
      // the sightings do not travel on.
      ++dropped_[reason::kUnverifiable];
      auto stripped = std::make_shared<StateSample>(*sample);
      stripped->state.observed.clear();
      result = std::move(stripped);
      break;
    }
    case FrameLog::Verdict::mismatch:
    case FrameLog::Verdict::later:
      ++dropped_[reason::kNotFramed];
      return nullptr;
  }
  if (!slot.accepted) slot.accepted.emplace();
  assign_pose(*slot.accepted, result->state);
  slot.accepted_from = from;
  return result;
}

void WorldNode::on_state(const std::shared_ptr<const StateSample>& incoming,
                         bus::WriterId writer) {
  if (incoming->mission_id != config_.mission_id) {
    ++dropped_[reason::kOtherMission];
    return;
  }
  const auto it = uavs_.find(incoming->state.uav);
  if (it == uavs_.end()) {
    ++dropped_[reason::kOutsideRoster];
    return;
  }
  // The process that holds the id writes it until it is lost; another is dropped meanwhile. Only
  // a plausible state binds a free id: a lie must not lock the true UAV out.
  if (const auto holder = binding_.holder(incoming->state.uav);
      holder && bus::participant_of(*holder) != bus::participant_of(writer)) {
    ++dropped_[reason::kAnotherWriter];
    return;
  }
  UavSlot& slot = it->second;
  const std::shared_ptr<const StateSample> sample = checked(incoming, writer, slot);
  if (!sample) return;
  binding_.accept(incoming->state.uav, writer);
  slot.writer = writer;
  if (!slot.live) {
    slot.live = true;
    log_.info("UAV " + std::to_string(it->first) + " joined");
  }
  // States come in tick order from one process; one from a restarted process starts again.
  const Tick tick = sample->state.tick;
  while (!slot.states.empty() && slot.states.back()->state.tick >= tick) slot.states.pop_back();
  slot.states.push_back(sample);
  while (slot.states.size() > kStatesKept) slot.states.pop_front();
  if (state_ == State::flying && config_.mode == TimeMode::lockstep) {
    advance_lockstep();
  } else if (state_ == State::waiting_for_team) {
    check_start();
  }
}

void WorldNode::on_lost(bus::WriterId writer) {
  binding_.release(writer);
  for (auto& [id, slot] : uavs_) {
    if (!slot.live || slot.writer != writer) continue;
    slot.live = false;
    // A restarted process starts again from its tick-0 state: its old states must not be taken
    // for newer ones.
    slot.states.clear();
    slot.last_relayed.reset();
    log_.info("UAV " + std::to_string(id) + " lost (liveliness): it leaves the team");
  }
  if (state_ == State::flying && config_.mode == TimeMode::lockstep) advance_lockstep();
}

void WorldNode::check_start() {
  if (state_ == State::waiting_for_team) {
    const std::size_t live = live_count();
    if (live == uavs_.size() &&
        static_cast<std::size_t>(clock_writer_->matched_readers()) >= live) {
      state_ = State::waiting_for_monitor;
      phase_since_ = time_.now();
    } else if (time_.now() >= phase_since_ + config_.start_timeout) {
      if (live == 0) {
        log_.error("no UAV joined within " + std::to_string(config_.start_timeout) +
                   " s (start uavcov-uav --id N for the roster's ids)");
        state_ = State::failed;
        return;
      }
      log_.info("start timeout: flying with " + std::to_string(live) + " of " +
                std::to_string(uavs_.size()) + " UAVs");
      state_ = State::waiting_for_monitor;
      phase_since_ = time_.now();
    }
  }
  if (state_ == State::waiting_for_monitor) {
    const bool wait = config_.mode == TimeMode::lockstep && config_.monitor_wait > 0.0;
    if (!wait || truth_writer_->matched_readers() > 0) {
      fly();
    } else if (time_.now() >= phase_since_ + config_.monitor_wait) {
      fly();
    } else if (!monitor_wait_told_) {
      monitor_wait_told_ = true;
      log_.info("waiting for a monitor (up to " +
                std::to_string(static_cast<int>(config_.monitor_wait)) +
                " s; --monitor-wait 0 starts without one)");
    }
  }
}

void WorldNode::fly() {
  state_ = State::flying;
  flying_since_ = phase_since_ = time_.now();
  log_.info("flying " + std::to_string(last_tick_) + " ticks (" +
            (config_.mode == TimeMode::lockstep ? std::string("lockstep")
                                                : "real time x" + std::to_string(config_.rate)) +
            ")");
  publish_tick(0, last_tick_ == 0);
  if (last_tick_ == 0) end();
}

bool WorldNode::owes_answer(const UavSlot& slot, Tick tick) const {
  return slot.live && slot.framed == tick - 1 &&
         (slot.states.empty() || slot.states.back()->state.tick < tick);
}

void WorldNode::advance_lockstep() {
  while (state_ == State::flying) {
    const Tick next = tick_ + 1;
    const bool answered = std::none_of(uavs_.begin(), uavs_.end(), [&](const auto& entry) {
      return owes_answer(entry.second, next);
    });
    if (!answered) return;
    publish_tick(next, next == last_tick_);
    phase_since_ = time_.now();
    if (next == last_tick_) end();
  }
}

// The latest state of each live UAV with a pose at or before `tick`, as the clock relays it.
// When a barrier timeout made the world skip one of a UAV's states, the observations of the
// skipped ones ride along with the newer state, so the team loses no sighting. Into `out`, whose
// elements are assigned over (their buffers kept).
void WorldNode::states_for(Tick tick, std::vector<UavState>& out) {
  std::size_t n = 0;
  for (auto& [id, slot] : uavs_) {
    if (!slot.live) continue;
    // Nearly always the newest state is the one (lockstep: every UAV answered this tick).
    auto it = slot.states.end();
    if (!slot.states.empty() && slot.states.back()->state.tick > tick) {
      it = std::upper_bound(slot.states.begin(), slot.states.end(), tick,
                            [](Tick t, const auto& s) { return t < s->state.tick; });
    }
    if (it == slot.states.begin()) continue;
    const UavState& latest = (*std::prev(it))->state;
    if (n == out.size()) out.emplace_back();
    UavState& relayed = out[n++];
    assign_pose(relayed, latest);  // the sightings below, each copied once
    if (!slot.last_relayed || *slot.last_relayed > latest.tick) {
      relayed.observed.assign(latest.observed.begin(), latest.observed.end());
    } else if (*slot.last_relayed < latest.tick) {
      // Those not relayed yet: ticks ascend, so they are the last ones up to `it` (nearly always
      // `latest` alone), found from there rather than from the oldest of the kStatesKept.
      auto first = it;
      while (first != slot.states.begin() && (*std::prev(first))->state.tick > *slot.last_relayed) {
        --first;
      }
      for (auto s = first; s != it; ++s) {
        relayed.observed.insert(relayed.observed.end(), (*s)->state.observed.begin(),
                                (*s)->state.observed.end());
      }
    }  // else relayed already: its sightings are not news
    slot.last_relayed = latest.tick;
  }
  out.resize(n);
}

void WorldNode::publish_tick(Tick k, bool finished) {
  tick_ = k;
  const double t = config_.scenario.time_of(k);
  // Loaned: every field set, the samples holding an earlier one's values (bus.hpp).
  TruthSample& truth = truth_writer_->loan();
  truth.mission_id = config_.mission_id;
  truth.tick = k;
  truth.time = t;
  sim_.truth(k, truth.targets);
  ClockSample& clock = clock_writer_->loan();
  clock.mission_id = config_.mission_id;
  clock.tick = k;
  clock.time = t;
  clock.finished = finished;
  clock.barrier_timeouts = static_cast<std::uint64_t>(barrier_timeouts_);
  states_for(k, clock.states);
  if (!finished) {
    positions_.clear();
    for (const UavState& s : clock.states) positions_.push_back({s.uav, s.position});
    compute_coverage(config_.scenario.camera, *config_.terrain, truth.targets, positions_,
                     coverage_);
    coverage_tick_ = k;
    sim_.camera_frames(k, truth.targets, positions_, coverage_, clock.frames);
    for (const CameraFrame& f : clock.frames) {
      uavs_[f.uav].framed = k;
      sent_frames_.add(f);
    }
  } else {
    clock.frames.clear();  // the last clock carries no frames
  }
  clock.dropped = dropped();
  truth_writer_->write_loaned();
  clock_writer_->write_loaned();
}

void WorldNode::end() { state_ = State::ending; }

void WorldNode::poll() {
  const double now = time_.now();
  switch (state_) {
    case State::waiting_for_team:
    case State::waiting_for_monitor:
      check_start();
      break;
    case State::flying:
      if (config_.mode == TimeMode::lockstep) {
        if (now < phase_since_ + config_.barrier_timeout) break;
        // The barrier timed out: the tick goes on with the latest state of each UAV that owes it.
        for (auto& [id, slot] : uavs_) {
          if (owes_answer(slot, tick_ + 1)) ++barrier_timeouts_;
        }
        publish_tick(tick_ + 1, tick_ + 1 == last_tick_);
        phase_since_ = now;
        if (tick_ == last_tick_) {
          end();
        } else {
          advance_lockstep();
        }
      } else {
        while (state_ == State::flying &&
               now >= flying_since_ + config_.scenario.time_of(tick_ + 1) / config_.rate) {
          publish_tick(tick_ + 1, tick_ + 1 == last_tick_);
          if (tick_ == last_tick_) end();
        }
      }
      break;
    case State::ending: {
      // Let the last samples reach the readers before the participant goes away.
      clock_writer_->flush(kFlushSeconds);
      truth_writer_->flush(kFlushSeconds);
      const double wall = now - flying_since_;
      char line[200];
      std::snprintf(line, sizeof line,
                    "%lld ticks in %.2f s (%.0f ticks/s), %lld barrier timeouts, %lld states "
                    "dropped (malformed or implausible)",
                    static_cast<long long>(tick_), wall,
                    wall > 0 ? static_cast<double>(tick_) / wall : 0.0,
                    static_cast<long long>(barrier_timeouts_),
                    static_cast<long long>([this] {
                      std::int64_t n = 0;
                      for (const auto& [why, count] : dropped()) n += count;
                      return n;
                    }()));
      log_.info(line);
      state_ = State::finished;
      break;
    }
    case State::finished:
    case State::failed:
      break;
  }
}

double WorldNode::next_poll() const {
  switch (state_) {
    case State::waiting_for_team:
    case State::waiting_for_monitor:
      return time_.now() + kStartPollPeriod;
    case State::flying:
      if (config_.mode == TimeMode::lockstep) return phase_since_ + config_.barrier_timeout;
      return flying_since_ + config_.scenario.time_of(tick_ + 1) / config_.rate;
    case State::ending:
      return time_.now();
    case State::finished:
    case State::failed:
      break;
  }
  return kNever;
}

void WorldNode::stop() {
  if (state_ == State::flying) {
    // Tell everyone the mission ends here, so that the monitor writes its report now.
    publish_tick(std::min(tick_ + 1, last_tick_), true);
    end();
  } else if (state_ == State::waiting_for_team || state_ == State::waiting_for_monitor) {
    state_ = State::finished;
  }
}

int WorldNode::exit_status() const { return state_ == State::failed ? kExitFailure : kExitOk; }

std::string WorldNode::state_name() const {
  switch (state_) {
    case State::waiting_for_team: return "waiting";
    case State::waiting_for_monitor: return "waiting";
    case State::flying: return "flying";
    case State::ending: return "ending";
    case State::finished: return "finished";
    case State::failed: return "failed";
  }
  return "?";
}

}  // namespace uavcov::nodes
