#include "uav_node.hpp"

#include "exit_status.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uavcov::nodes {

namespace {

// A late joiner waits at most this long for its teammates' snapshots before its first step.
constexpr double kLateBriefing = 1.0;
// The duplicate-id check ends once discovery has been quiet this long.
constexpr double kDiscoverySettled = 0.3;
// Beyond its own length, the duplicate-id check gives discovery at most this much more.
constexpr double kIdCheckSlack = 2.0;
// Polling while a check or a briefing is under way.
constexpr double kBusyPoll = 0.05;
// A world that left us out of its clock hears our state again this often.
constexpr double kAnnouncePeriod = 1.0;

bool in_roster(const Scenario& s, UavId id) {
  return std::any_of(s.uavs.begin(), s.uavs.end(), [id](const UavSpec& u) { return u.id == id; });
}

}  // namespace

Tick snapshot_interval(const Scenario& scenario) {
  return std::max<Tick>(1, std::llround(1.0 / scenario.dt));
}

UavNode::UavNode(UavConfig config, bus::Bus& bus, const Timebase& time, Log& log)
    : config_(std::move(config)), bus_(bus), time_(time), log_(log) {}

void UavNode::start() {
  log_.info("waiting for the mission");
  mission_reader_ =
      bus_.read_missions([this](const auto& m, bus::WriterId w) { on_mission(m, w); });
}

std::string UavNode::state_name() const {
  switch (state_) {
    case State::waiting: return "waiting";
    case State::checking_id: return "briefed";
    case State::briefed: return "briefed";
    case State::joining: return "briefed";
    case State::flying: return "flying";
    case State::holding: return "holding";
    case State::finishing: return "finishing";
    case State::finished: return "finished";
    case State::failed: return "failed";
  }
  return "?";
}

std::vector<UavId> UavNode::teammates() const {
  std::vector<UavId> ids;
  for (const auto& [id, t] : team_) ids.push_back(id);
  return ids;
}

void UavNode::fail(int status, const std::string& why) {
  log_.error(why);
  exit_status_ = status;
  state_ = State::failed;
}

Counts UavNode::dropped() const {
  Counts all = dropped_;
  for (const auto* reader : {&clock_reader_, &state_reader_, &belief_reader_}) {
    if (!*reader) continue;
    for (const auto& [why, n] : (*reader)->dropped()) {
      all[std::string(reason::kMalformed) + ": " + why] += n;
    }
  }
  return all;
}

void UavNode::on_mission(const std::shared_ptr<const MissionSample>& sample,
                         bus::WriterId writer) {
  if (state_ == State::waiting) {
    mission_from_ = bus::participant_of(writer);
    if (!in_roster(sample->mission.scenario, config_.id)) {
      std::string ids;
      for (const UavSpec& u : sample->mission.scenario.uavs) {
        ids += (ids.empty() ? "" : ", ") + std::to_string(u.id);
      }
      fail(kExitUsage, "id " + std::to_string(config_.id) + " is not in the roster of mission " +
                           sample->mission_id + " (" + ids + ")");
      return;
    }
    brief(sample);
    return;
  }
  if (state_ != State::holding || sample->mission_id == mission_->mission_id) return;
  // A restarted world is a new mission: it starts again at tick 0, so the UAV starts again as a
  // freshly launched one (own pose from the roster, empty belief, briefed by the durable
  // snapshots); nothing of the old mission's time base carries over.
  if (sample->mode != mission_->mode || !in_roster(sample->mission.scenario, config_.id)) {
    fail(kExitFailure, "new mission " + sample->mission_id +
                           " has another mode or leaves us out of its roster: stopping");
    return;
  }
  log_.info("new mission " + sample->mission_id + " (the world restarted): re-briefing from tick 0");
  mission_from_ = bus::participant_of(writer);
  binding_ = {};
  frames_.clear();
  published_.clear();
  published_newest_ = 0;
  newest_clock_tick_ = -1;
  pending_.clear();
  newest_.reset();
  team_.clear();
  snapshots_.clear();
  last_clock_.reset();
  left_out_since_.reset();
  last_stepped_ = -1;
  brief(sample);
}

bool UavNode::brief(const std::shared_ptr<const MissionSample>& sample) {
  mission_ = sample;
  trust_.emplace(mission_->mission);
  make_readers();
  if (config_.identity_check > 0.0 && state_ == State::waiting) {
    state_ = State::checking_id;
    check_since_ = check_stable_since_ = time_.now();
    check_matched_ = -1;
    return true;
  }
  go_live();
  return true;
}

void UavNode::make_readers() {
  const bus::ReaderOptions options = reader_options(*mission_);
  // Lockstep: the clock brings the teammates' states, and a teammates' reader would make every
  // UAV discover every other (through a discovery server too, which passes on only the
  // participants a client shares a topic with): it is made only for the duplicate-id check.
  state_reader_.reset();
  if (!lockstep() || (config_.identity_check > 0.0 && state_ == State::waiting)) {
    state_reader_ = bus_.read_states(
        options, [this](const auto& s, bus::WriterId w) { on_state(s, w); },
        [this](bus::WriterId w) { on_lost(w); });
  }
  // Lockstep: snapshots brief only a late joiner, which makes its reader when it finds it is one.
  belief_reader_.reset();
  if (!lockstep()) {
    belief_reader_ =
        bus_.read_beliefs(options, [this](const auto& b, bus::WriterId w) { on_belief(b, w); });
  }
  // Lockstep: each tick is answered on the transport's thread as it arrives (bus.hpp), as the bare
  // barrier does; handing it to the main thread cost two more context switches per UAV and tick.
  bus::ReaderOptions clock_options = options;
  clock_options.on_arrival = lockstep();
  // Real time checks the teammates' sightings against their frames (FrameLog); lockstep takes
  // only its own from each clock, and at N = 64 converting the other 63 was a tenth of its work.
  if (lockstep()) clock_options.only_frame_of = config_.id;
  clock_reader_ =
      bus_.read_clock(clock_options, [this](const auto& c, bus::WriterId w) { on_clock(c, w); });
}

void UavNode::go_live() {
  const double mission_vmax = mission_->mission.scenario.uav.vmax;
  if (config_.agent.vmax && *config_.agent.vmax > mission_vmax) {
    // Every receiver drops a state that flew faster than the mission's vmax (trust.hpp).
    fail(kExitUsage, "--vmax " + std::to_string(*config_.agent.vmax) + " exceeds the mission's " +
                         std::to_string(mission_vmax) +
                         " m/s: the world and the team would drop our states");
    return;
  }
  if (lockstep()) state_reader_.reset();  // the check is over; the clock brings the team
  if (!state_writer_) {
    state_writer_ = bus_.state_writer(mission_->mode, mission_->mission.scenario.comm.radio);
    belief_writer_ = bus_.belief_writer();
  }
  agent_.emplace(mission_->mission, config_.id, config_.agent);
  inbox_.emplace(mission_->mission.scenario, config_.id);
  // Before the first clock: the world puts our frame in no clock before it has our first state.
  state_ = State::briefed;
  publish(agent_->initial_state());
  log_.info("briefed on " + mission_->mission.scenario.name + " (mission " + mission_->mission_id +
            "), ready");
}

void UavNode::check_id() {
  const double now = time_.now();
  const std::int32_t matched = state_reader_->matched_writers();
  if (matched != check_matched_) {
    check_matched_ = matched;
    check_stable_since_ = now;
  }
  const bool settled = now >= check_since_ + config_.identity_check &&
                       now >= check_stable_since_ + kDiscoverySettled &&
                       static_cast<std::int32_t>(check_heard_.size()) >= matched;
  if (settled || now >= check_since_ + config_.identity_check + kIdCheckSlack) go_live();
}

void UavNode::publish(const UavState& state) {
  // A state sent again keeps its number: only a new tick's state is a new message.
  if (state.tick != sequenced_tick_ || sequence_ == 0) {
    ++sequence_;
    sequenced_tick_ = state.tick;
  }
  // The pose is kept (not the sightings): what the clock relays under our id is checked against it.
  if (published_.empty() || published_[published_newest_].tick != state.tick) {
    const OwnPose pose{state.tick, state.position, state.heading};
    if (published_.size() < static_cast<std::size_t>(kFramesKept)) {
      published_.push_back(pose);
      published_newest_ = published_.size() - 1;
    } else {
      published_newest_ = (published_newest_ + 1) % published_.size();
      published_[published_newest_] = pose;
    }
  }
  // Loaned: every field set, the sample holding an earlier one's values (bus.hpp).
  StateSample& sample = state_writer_->loan();
  sample.mission_id = mission_->mission_id;
  sample.session = config_.session;
  sample.state = state;
  sample.state.sequence = sequence_;
  state_writer_->write_loaned();
  last_write_ = last_state_ = time_.now();
}

void UavNode::raise_id_fault(const std::string& detail) {
  if (faults_[fault::kIdInUse]++ == 0) {
    log_.warning("another writer publishes as UAV " + std::to_string(config_.id) + " (" + detail +
                 "): two UAVs share an id; the report counts it");
  }
}

// What the world relays under our id must be a state we wrote: anything else is another writer
// flying our id (one the world took for us).
void UavNode::check_own_relay(const ClockSample& clock) {
  for (const UavState& s : clock.states) {
    if (s.uav != config_.id) continue;
    // From the newest: the clock relays the state we answered it with. Ticks ascend.
    const OwnPose* ours = nullptr;
    for (std::size_t back = 0; back < published_.size(); ++back) {
      const OwnPose& p =
          published_[(published_newest_ + published_.size() - back) % published_.size()];
      if (p.tick <= s.tick) {
        ours = &p;
        break;
      }
    }
    if (ours == nullptr || ours->tick != s.tick || ours->position != s.position ||
        ours->heading != s.heading) {
      raise_id_fault("the clock of tick " + std::to_string(clock.tick) +
                     " relays a state we did not write");
    }
    return;
  }
}

// Each clock carries our camera frame and, in lockstep, exactly the teammates' states the world
// used for that tick: what the in-process runner of old handed each agent.
void UavNode::on_clock(const std::shared_ptr<const ClockSample>& clock, bus::WriterId writer) {
  if (clock->mission_id != mission_->mission_id) return;
  if (state_ == State::finishing || state_ == State::finished || state_ == State::failed) return;
  // Only the mission's own world writes its clock: on an open bus anyone could say "finished".
  if (bus::participant_of(writer) != mission_from_) {
    ++dropped_[reason::kForeignWorld];
    return;
  }
  if (const char* why = trust_->tick_and_time(clock->tick, clock->time, trust_->last_tick())) {
    ++dropped_[why];
    return;
  }
  newest_clock_tick_ = std::max(newest_clock_tick_, clock->tick);
  if (lockstep()) {
    check_own_relay(*clock);
  } else {
    frames_.add(*clock);
  }
  if (clock->finished) {
    // The last clock carries no frames: that is the end, not being left out of the team.
    last_clock_came_ = true;
    state_ = State::finishing;
    return;
  }
  last_clock_ = time_.now();
  if (state_ == State::holding) {
    state_ = State::flying;
    log_.info("the world is back (tick " + std::to_string(clock->tick) + "): resuming");
  }
  if (state_ == State::checking_id) return;  // no frame of ours before our first state
  const auto own = std::find_if(clock->frames.begin(), clock->frames.end(),
                                [&](const CameraFrame& f) { return f.uav == config_.id; });
  if (own == clock->frames.end()) {  // not (yet, or no longer) in the world's team
    if (!left_out_since_) {
      left_out_since_ = time_.now();
      if (state_ != State::briefed) {
        log_.info("tick " + std::to_string(clock->tick) +
                  " came without our frame: not in the world's team");
      }
    }
    return;
  }
  left_out_since_.reset();
  if (own->tick <= last_stepped_) return;
  if (!lockstep()) {
    // Real time: late frames are stale; poll() acts on the newest with the team's latest news.
    newest_ = clock;
    if (state_ == State::briefed) state_ = State::flying;
    return;
  }
  if (state_ == State::briefed) {
    if (own->tick != 0) {
      // Joined a mission in flight: read the teammates' snapshots before the first step
      // (poll makes the reader; an on-arrival handler may not).
      state_ = State::joining;
      joining_since_ = time_.now();
    } else {
      state_ = State::flying;  // flying from the start: there is nothing to be briefed on
    }
  }
  if (state_ == State::joining) {
    if (pending_.empty() || pending_.back()->tick < clock->tick) pending_.push_back(clock);
    return;
  }
  step(*clock, *own);
}

void UavNode::step(const ClockSample& clock, const CameraFrame& frame) {
  const Scenario& s = mission_->mission.scenario;
  // Lockstep merges only what the state channel has delivered already, which keeps runs
  // identical to the in-process runner; real time merges everything.
  const double up_to = lockstep() ? s.time_of(frame.tick - 1) : frame.time;
  for (const BeliefSnapshot& b : snapshots_) agent_->merge_snapshot(b, up_to);
  snapshots_.clear();
  // Lockstep: the teammates' states reach the UAV inside the clock. Without a link model the
  // decisions see them as they came (the paper's perfect links), and the inbox only measures.
  std::vector<UavState> heard;
  if (lockstep()) {
    for (const UavState& teammate : clock.states) {
      inbox_->offer(teammate, frame.tick, agent_->state().position);
    }
    // The clock relays the newest state of every UAV the world has live: one missing from it
    // has left the team (not been lost on a link), so it leaves the partition now, not once
    // comm.max_age stops trusting its last state.
    for (const UavSpec& u : s.uavs) {
      const auto relayed = [&](const UavState& t) { return t.uav == u.id; };
      if (u.id != config_.id && std::none_of(clock.states.begin(), clock.states.end(), relayed)) {
        inbox_->forget(u.id);
      }
    }
  } else {
    heard = heard_team();
  }
  const std::vector<UavState>& modelled = inbox_->team_at(frame.tick);
  const std::vector<UavState>& team =
      inbox_->modelled() ? modelled : lockstep() ? clock.states : heard;
  // In place: publish copies it into the loaned sample, whose buffers it reuses.
  const UavState& next = agent_->advance(frame, team);
  last_stepped_ = frame.tick;
  const bool snapshot_due = next.tick % snapshot_interval(s) == 0;
  publish(next);
  if (snapshot_due) {
    BeliefSample snapshot{mission_->mission_id, agent_->snapshot(), dropped(), faults_};
    snapshot.snapshot.links = inbox_->receipts();
    belief_writer_->write(std::move(snapshot));
  }
}

std::vector<UavState> UavNode::heard_team() {
  std::vector<UavState> heard;
  heard.reserve(team_.size());
  for (auto& [id, t] : team_) {
    UavState h = t.latest;
    for (auto it = t.sightings.begin(); it != t.sightings.end();) {
      switch (frames_.check(id, it->first, it->second)) {
        case FrameLog::Verdict::verified:
          h.observed.insert(h.observed.end(), it->second.begin(), it->second.end());
          it = t.sightings.erase(it);
          break;
        case FrameLog::Verdict::later:
          ++it;  // our clock with that frame has not come yet
          break;
        case FrameLog::Verdict::earlier:
          ++dropped_[reason::kUnverifiable];
          it = t.sightings.erase(it);
          break;
        case FrameLog::Verdict::mismatch:
          ++dropped_[reason::kNotFramed];
          it = t.sightings.erase(it);
          break;
      }
    }
    heard.push_back(std::move(h));
  }
  return heard;
}

void UavNode::on_state(const std::shared_ptr<const StateSample>& sample, bus::WriterId writer) {
  const UavState& s = sample->state;
  if (state_ == State::checking_id) check_heard_.insert(writer);
  if (s.uav == config_.id) {
    if (sample->session == config_.session) return;
    if (state_ == State::checking_id) {
      fail(kExitUsage, "UAV id " + std::to_string(config_.id) +
                           " is already flying on this domain (another uavcov-uav --id " +
                           std::to_string(config_.id) +
                           " is running); refusing to start a second one");
    } else {
      foreign_sessions_.insert(sample->session);
      raise_id_fault("session " + std::to_string(sample->session));
    }
    return;
  }
  if (lockstep()) return;
  if (sample->mission_id != mission_->mission_id) {
    ++dropped_[reason::kOtherMission];
    return;
  }
  if (!in_roster(mission_->mission.scenario, s.uav)) {
    ++dropped_[reason::kOutsideRoster];
    return;
  }
  // Only a plausible state binds a free id: a lie must not lock the true teammate out.
  if (const auto holder = binding_.holder(s.uav);
      holder && bus::participant_of(*holder) != bus::participant_of(writer)) {
    ++dropped_[reason::kAnotherWriter];
    return;
  }
  if (take_teammate(*sample, writer)) binding_.accept(s.uav, writer);
}

// Real time: a teammate's state, heard directly. Its pose is checked against the mission and its
// previous one; its sightings wait until our clock brings the frame they claim.
bool UavNode::take_teammate(const StateSample& sample, bus::WriterId writer) {
  const UavState& s = sample.state;
  const auto [it, fresh] = team_.try_emplace(s.uav);
  Teammate& t = it->second;
  const bool same_process = !fresh && bus::participant_of(t.writer) == bus::participant_of(writer);
  if (same_process && s.tick <= t.latest.tick) return true;  // an older state, or one we have
  const Tick newest_believable = clock_tick() + tick_window(*mission_);
  if (const char* why = trust_->state(s, same_process ? &t.latest : nullptr, newest_believable)) {
    ++dropped_[why];
    if (fresh) team_.erase(it);
    return false;
  }
  // Real time: the link model applies on receipt, on top of what the network lost.
  if (inbox_ && !inbox_->offer(s, std::max<Tick>(last_stepped_, 0), agent_->state().position)) {
    // The modelled radio lost it, yet the process lives: not silent. How long its last delivered
    // state is trusted is comm.max_age's to say, as in lockstep.
    if (fresh) {
      team_.erase(it);
    } else {
      t.heard = time_.now();
    }
    return false;
  }
  if (fresh && state_writer_) {
    log_.info("teammate " + std::to_string(s.uav) + " joined: partition over " +
              std::to_string(team_.size() + 1) + " UAVs");
  }
  if (!same_process) t.sightings.clear();
  if (!s.observed.empty()) {
    t.sightings.emplace_back(s.tick, s.observed);
    if (t.sightings.size() > static_cast<std::size_t>(kFramesKept)) {
      ++dropped_[reason::kUnverifiable];
      t.sightings.pop_front();
    }
  }
  t.latest = s;
  t.latest.observed.clear();
  t.writer = writer;
  t.heard = time_.now();
  return true;
}

void UavNode::forget_teammate(UavId id, const std::string& why) {
  if (team_.erase(id) == 0) return;
  if (inbox_) inbox_->forget(id);
  log_.info("teammate " + std::to_string(id) + " lost (" + why + "): partition over " +
            std::to_string(team_.size() + 1) + " UAVs");
}

// A teammate whose state writer lost its liveliness (killed, or cut off by a partition) leaves
// our partition until its states come again.
void UavNode::on_lost(bus::WriterId writer) {
  binding_.release(writer);
  for (const auto& [id, t] : team_) {
    if (t.writer == writer) {
      forget_teammate(id, "liveliness");
      return;
    }
  }
}

// Also one silent for 1.5 leases (DDS names only the last of two writers lost close together).
void UavNode::watch_teammates() {
  const double now = time_.now();
  for (auto it = team_.begin(); it != team_.end();) {
    const UavId id = it->first;
    const bool silent = now >= it->second.heard + 1.5 * bus::kLivelinessLease;
    ++it;
    if (silent) forget_teammate(id, "silent for 1.5 s");
  }
}

void UavNode::on_belief(const std::shared_ptr<const BeliefSample>& sample, bus::WriterId writer) {
  if (sample->snapshot.uav == config_.id || sample->mission_id != mission_->mission_id) return;
  if (!in_roster(mission_->mission.scenario, sample->snapshot.uav)) {
    ++dropped_[reason::kOutsideRoster];
    return;
  }
  // Real time binds each id to one process (its states' liveliness frees it); a lockstep late
  // joiner reads the snapshots once, with no state reader to tell a restarted teammate.
  if (const auto holder = binding_.holder(sample->snapshot.uav);
      state_reader_ && holder && bus::participant_of(*holder) != bus::participant_of(writer)) {
    ++dropped_[reason::kAnotherWriter];
    return;
  }
  const Scenario& s = mission_->mission.scenario;
  const double newest_believable = s.time_of(clock_tick() + tick_window(*mission_));
  if (const char* why = trust_->belief(sample->snapshot, newest_believable)) {
    ++dropped_[why];
    return;
  }
  if (inbox_ && !inbox_->offer_snapshot(sample->snapshot, agent_->state().position)) return;
  snapshots_.push_back(sample->snapshot);
  if (state_ == State::joining) brief_late_joiner();
}

// Steps the frames that waited once every teammate's snapshot came, or kLateBriefing passed.
void UavNode::brief_late_joiner() {
  if (!belief_reader_) return;
  std::set<UavId> briefed_by;
  for (const BeliefSnapshot& b : snapshots_) briefed_by.insert(b.uav);
  const std::size_t teammates = mission_->mission.scenario.uavs.size() - 1;
  if (briefed_by.size() < teammates && time_.now() < joining_since_ + kLateBriefing) return;
  log_.info("briefed by " + std::to_string(briefed_by.size()) + " of " +
            std::to_string(teammates) + " teammates' snapshots");
  state_ = State::flying;
  for (; !pending_.empty(); pending_.pop_front()) {
    const ClockSample& clock = *pending_.front();
    const auto own = std::find_if(clock.frames.begin(), clock.frames.end(),
                                  [&](const CameraFrame& f) { return f.uav == config_.id; });
    step(clock, *own);
  }
}

// The state writer's liveliness is manual: each state written asserts it, and while there is
// nothing to write (waiting for a clock, holding without a world) the UAV asserts it here, so
// that only a dead, paused or cut-off process is taken for lost. Until the first clock comes the
// state itself is sent again once a lease: a world that took us for lost while the team was
// still starting (a loaded machine can starve a process for a lease) takes us back.
void UavNode::keep_alive() {
  const double now = time_.now();
  // Deadlines are compared as next_poll() computes them, so that a poll at the deadline acts.
  if (!last_clock_ && now >= last_state_ + bus::kLivelinessLease) {
    publish(agent_->state());
    return;
  }
  if (now < last_write_ + bus::kLivelinessLease / bus::kAssertionsPerLease) return;
  state_writer_->assert_alive();
  last_write_ = now;
}

// Real time: no clock for world_timeout means the world is gone. Nothing moves without it (it
// owns the clock and our camera), so the UAV holds its last pose and says so once; a restarted
// world's new mission re-briefs it (on_mission).
void UavNode::watch_world() {
  if (!last_clock_ || state_ != State::flying) return;
  if (time_.now() < *last_clock_ + config_.world_timeout) return;
  const double silent = time_.now() - *last_clock_;
  state_ = State::holding;
  char line[160];
  std::snprintf(line, sizeof line,
                "no clock from the world for %.1f s: holding at tick %lld until it returns", silent,
                static_cast<long long>(agent_->state().tick));
  log_.info(line);
}

// A world that dropped us (our link was cut long enough for our liveliness to lapse) sends
// clocks without our frame, and we step only on a frame: without this the two would wait for
// each other for ever. Our latest state, sent again, lets the world take us back into the team.
void UavNode::announce_if_left_out() {
  const double now = time_.now();
  if (!left_out_since_ || now < *left_out_since_ + kAnnouncePeriod ||
      now < last_announce_ + kAnnouncePeriod) {
    return;
  }
  last_announce_ = now;
  log_.info("the world's clock goes on without us: announcing our state again");
  publish(agent_->state());
}

void UavNode::poll() {
  switch (state_) {
    case State::waiting:
    case State::finished:
    case State::failed:
      return;
    case State::checking_id:
      check_id();
      return;
    case State::finishing:
      if (last_clock_came_) log_.info("the mission's last clock came");
      if (state_writer_) state_writer_->flush(2.0);
      state_ = State::finished;
      return;
    case State::joining:
      if (!belief_reader_) {
        log_.info("joined a mission in flight: reading the teammates' belief snapshots first");
        belief_reader_ = bus_.read_beliefs(reader_options(*mission_), [this](const auto& b, bus::WriterId w) {
          on_belief(b, w);
        });
      }
      brief_late_joiner();
      break;
    case State::briefed:
    case State::flying:
    case State::holding:
      break;
  }
  if (state_ == State::failed) return;
  if (lockstep() && state_ == State::flying && belief_reader_ && agent_->state().tick > 0) {
    // The teammates' states in every clock carry all the team learns (merging snapshots on top
    // was measured to change nothing), so after the snapshots that brief a late joiner the N^2
    // belief deliveries would be pure cost.
    belief_reader_.reset();
  }
  if (!lockstep()) {
    watch_teammates();
    if (newest_ && state_ == State::flying) {
      const ClockSample& clock = *newest_;
      const auto own = std::find_if(clock.frames.begin(), clock.frames.end(),
                                    [&](const CameraFrame& f) { return f.uav == config_.id; });
      step(clock, *own);
      newest_.reset();
    }
    watch_world();
  }
  announce_if_left_out();
  keep_alive();
}

double UavNode::next_poll() const {
  const double now = time_.now();
  switch (state_) {
    case State::waiting:
    case State::finished:
    case State::failed:
      return kNever;
    case State::checking_id:
    case State::joining:
      return now + kBusyPoll;
    case State::finishing:
      return now;
    case State::briefed:
    case State::flying:
    case State::holding:
      break;
  }
  // Liveliness is asserted kAssertionsPerLease times a lease; until the first clock the state
  // itself is also sent again every lease (keep_alive).
  double next = last_write_ + bus::kLivelinessLease / bus::kAssertionsPerLease;
  if (!last_clock_) next = std::min(next, last_state_ + bus::kLivelinessLease);
  if (newest_) next = now;
  if (left_out_since_) {
    next = std::min(next, std::max(*left_out_since_, last_announce_) + kAnnouncePeriod);
  }
  if (mission_ && !lockstep()) {
    if (last_clock_ && state_ == State::flying) next = std::min(next, *last_clock_ + config_.world_timeout);
    for (const auto& [id, t] : team_) next = std::min(next, t.heard + 1.5 * bus::kLivelinessLease);
  }
  return next;
}

void UavNode::stop() {
  if (state_ == State::finished || state_ == State::failed) return;
  state_ = State::finishing;
}

}  // namespace uavcov::nodes
