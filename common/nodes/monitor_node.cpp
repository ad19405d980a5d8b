#include "monitor_node.hpp"

#include "exit_status.hpp"
#include "uav_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uavcov::nodes {

namespace {

// A tick still incomplete when this many later ticks are complete, and after this long, is given
// up as missed. Both are needed: at start-up a late-matched writer's history (a UAV's tick-0
// state) can arrive after many later ticks from the other writers.
constexpr Tick kGiveUpAfter = 2 * bus::kLockstepWindow;
constexpr double kGiveUpSeconds = 1.0;
// How long a monitor that joined in flight collects ticks before it picks the first it records.
constexpr double kHistorySettles = 0.5;

std::string uav_topic(UavId id) { return "uav_state/uav" + std::to_string(id); }

// The entry of `tick` in a tick-ordered window, made if absent.
template <typename T>
T& entry(std::deque<std::pair<Tick, T>>& window, Tick tick) {
  // Nearly always the newest: at the back (an insert at the front of an empty deque takes a new
  // block every time).
  if (window.empty() || window.back().first < tick) return window.emplace_back(tick, T{}).second;
  auto it = std::lower_bound(window.begin(), window.end(), tick,
                             [](const auto& e, Tick t) { return e.first < t; });
  if (it == window.end() || it->first != tick) it = window.insert(it, {tick, T{}});
  return it->second;
}

template <typename T>
const T* find(const std::deque<std::pair<Tick, T>>& window, Tick tick) {
  // Nearly always the newest (the tick that just came), or nothing newer.
  if (window.empty() || window.back().first < tick) return nullptr;
  if (window.back().first == tick) return &window.back().second;
  auto it = std::lower_bound(window.begin(), window.end(), tick,
                             [](const auto& e, Tick t) { return e.first < t; });
  return it != window.end() && it->first == tick ? &it->second : nullptr;
}

// Drops the entries before `tick`.
template <typename T>
void forget_before(std::deque<std::pair<Tick, T>>& window, Tick tick) {
  while (!window.empty() && window.front().first < tick) window.pop_front();
}

}  // namespace

MonitorNode::MonitorNode(MonitorConfig config, bus::Bus& bus, const Timebase& time, Log& log)
    : config_(std::move(config)), bus_(bus), time_(time), log_(log) {}

void MonitorNode::start() {
  log_.info("waiting for the mission");
  mission_reader_ =
      bus_.read_missions([this](const auto& m, bus::WriterId w) { on_mission(m, w); });
  terrain_reader_ =
      bus_.read_terrain([this](const auto& t, bus::WriterId w) { on_terrain(t, w); });
  last_progress_ = time_.now();
}

std::string MonitorNode::state_name() const {
  switch (state_) {
    case State::waiting: return "waiting";
    case State::recording: return "flying";
    case State::finished: return "finished";
  }
  return "?";
}

void MonitorNode::on_mission(const std::shared_ptr<const MissionSample>& sample,
                             bus::WriterId writer) {
  if (state_ != State::waiting) return;
  offered_mission_ = sample;
  mission_from_ = bus::participant_of(writer);
  begin_recording();
}

void MonitorNode::on_terrain(const std::shared_ptr<const TerrainSample>& sample,
                             bus::WriterId writer) {
  if (state_ != State::waiting) return;
  offered_terrain_ = sample;
  terrain_from_ = bus::participant_of(writer);
  begin_recording();
}

// The mission and its terrain, once both of the same mission have come from the same world.
void MonitorNode::begin_recording() {
  if (!offered_mission_ || !offered_terrain_ ||
      offered_mission_->mission_id != offered_terrain_->mission_id ||
      mission_from_ != terrain_from_) {
    return;
  }
  mission_ = offered_mission_;
  terrain_ = offered_terrain_;
  trust_.emplace(mission_->mission);
  state_ = State::recording;
  log_.info("mission " + mission_->mission_id + " (" + mission_->mission.scenario.name + ", " +
            (mission_->mode == TimeMode::lockstep ? "lockstep" : "real time") + ")");
  if (!config_.checkpoint.empty()) resume_from_checkpoint();
  const bus::ReaderOptions options = reader_options(*mission_);
  clock_reader_ =
      bus_.read_clock(options, [this](const auto& c, bus::WriterId w) { on_clock(c, w); });
  belief_reader_ =
      bus_.read_beliefs(options, [this](const auto& b, bus::WriterId) { on_belief(b); });
  if (mission_->mode == TimeMode::realtime) {
    // Only to count what the UAVs publish: the states the world used come inside the clock.
    bus::ReaderOptions every = options;
    every.every_sample = true;
    state_reader_ = bus_.read_states(
        every, [this](const auto& s, bus::WriterId) { on_state(s); }, {});
  }
  // Last: a lockstep world starts flying when it sees this reader.
  truth_reader_ =
      bus_.read_truth(options, [this](const auto& t, bus::WriterId w) { on_truth(t, w); });
}

// Only the mission's world writes the clock and the truth, and only ticks of the mission: on an
// open bus anyone could say "finished", or fill the history with a far-future tick.
bool MonitorNode::from_the_world(Tick tick, double time, bus::WriterId writer) {
  if (bus::participant_of(writer) != mission_from_) {
    ++dropped_[reason::kForeignWorld];
    return false;
  }
  if (const char* why = trust_->tick_and_time(tick, time, trust_->last_tick())) {
    ++dropped_[why];
    return false;
  }
  return true;
}

void MonitorNode::on_clock(const std::shared_ptr<const ClockSample>& clock, bus::WriterId writer) {
  if (clock->mission_id != mission_->mission_id || state_ != State::recording) return;
  if (!from_the_world(clock->tick, clock->time, writer)) return;
  // A tick recorded already (a restarted monitor's checkpoint holds it) is not news; the end is.
  if (resumed_up_to_ && clock->tick <= *resumed_up_to_) {
    if (clock->finished && !finished_at_) {
      finished_at_ = clock->tick;
      finished_seen_ = time_.now();
      check_end();
    }
    return;
  }
  if (clocks_.empty() && !next_tick_) first_clock_seen_ = time_.now();
  entry(clocks_, clock->tick) = {clock, time_.now()};
  barrier_timeouts_ = std::max(barrier_timeouts_, clock->barrier_timeouts);
  if (clocks_.back().first == clock->tick) world_dropped_ = clock->dropped;
  if (clock->finished && !finished_at_) {
    finished_at_ = clock->tick;
    finished_seen_ = time_.now();
  }
  ++clock_account_.received;
  advance();
}

void MonitorNode::on_truth(const std::shared_ptr<const TruthSample>& truth, bus::WriterId writer) {
  if (truth->mission_id != mission_->mission_id || state_ != State::recording) return;
  if (!from_the_world(truth->tick, truth->time, writer)) return;
  if (resumed_up_to_ && truth->tick <= *resumed_up_to_) return;
  entry(truth_, truth->tick) = truth;
  ++truth_account_.received;
  advance();
}

void MonitorNode::on_state(const std::shared_ptr<const StateSample>& sample) {
  if (sample->mission_id != mission_->mission_id) return;
  const auto [first, fresh] = first_heard_.try_emplace(sample->state.uav, sample->state.tick);
  if (!fresh) first->second = std::min(first->second, sample->state.tick);
  ++topics_["uav_state"].received;
  ++topics_[uav_topic(sample->state.uav)].received;
}

void MonitorNode::on_belief(const std::shared_ptr<const BeliefSample>& sample) {
  if (sample->mission_id != mission_->mission_id) return;
  ++topics_["team_belief"].received;
  const UavId id = sample->snapshot.uav;
  const auto& roster = mission_->mission.scenario.uavs;
  if (std::none_of(roster.begin(), roster.end(), [id](const UavSpec& u) { return u.id == id; })) {
    ++dropped_[reason::kOutsideRoster];
    return;
  }
  uav_dropped_[id] = sample->dropped;
  uav_faults_[id] = sample->faults;
  const BeliefSnapshot& snapshot = sample->snapshot;
  const auto [it, fresh] = newest_links_.try_emplace(id);
  if (fresh || snapshot.time >= it->second.time) {
    it->second.uav = id;
    it->second.time = snapshot.time;
    it->second.links = snapshot.links;
  }
}

// The tick's data, when complete: the clock (with the states the world used) and the truth.
bool MonitorNode::complete(Tick k) const {
  return find(clocks_, k) != nullptr && find(truth_, k) != nullptr;
}

void MonitorNode::record(Tick k) {
  const Scenario& s = mission_->mission.scenario;
  const ClockSample& clock = *find(clocks_, k)->clock;
  if (!recorder_ && k > 0) {
    log_.info("joined late: statistics cover t >= " + std::to_string(s.time_of(k)) + " s");
  }
  const std::vector<TargetTruth>& truth = (*find(truth_, k))->targets;
  take(k, truth, clock.states, config_.coverage_of ? config_.coverage_of(k, clock.states) : nullptr);
  if (config_.on_tick) {
    config_.on_tick({*mission_, *terrain_, clock, **find(truth_, k), recorder_->tau_so_far(k), topics_});
  }
  if (checkpoint_) {
    checkpoint_->tick(k, truth, clock.states);
    commit_checkpoint(false);
  }
}

void MonitorNode::take(Tick k, const std::vector<TargetTruth>& truth,
                       const std::vector<UavState>& states, const TickCoverage* coverage) {
  const Scenario& s = mission_->mission.scenario;
  if (!recorder_) recorder_.emplace(s, terrain_->terrain, k);
  if (coverage != nullptr) {
    recorder_->record(k, truth, states, *coverage);
  } else {
    recorder_->record(k, truth, states);
  }
  for (const UavState& st : states) {
    worst_state_age_ = std::max(worst_state_age_, s.time_of(k) - st.time);
  }
  clock_account_.expected += 1;
  truth_account_.expected += 1;
  // In real time the world may use a UAV's state for two ticks (the next one was late): a state
  // is expected once. In lockstep the monitor does not read the state topic.
  if (mission_->mode == TimeMode::realtime) {
    for (const UavState& st : states) {
      const auto heard = first_heard_.find(st.uav);
      if (heard == first_heard_.end() || st.tick < heard->second) continue;
      const auto [last, fresh] = last_counted_state_.try_emplace(st.uav, st.tick);
      if (!fresh && last->second == st.tick) continue;
      last->second = st.tick;
      topics_["uav_state"].expected += 1;
      topics_[uav_topic(st.uav)].expected += 1;
    }
  }
  last_recorded_ = k;
  uavs_alive_ = states.size();
}

void MonitorNode::advance() {
  if (!next_tick_) {
    if (clocks_.empty()) return;
    // A reader matched in flight gets the writer's history and the live ticks in no certain
    // order: unless tick 0 came, wait a moment for earlier ticks before the first is chosen.
    if (clocks_.front().first > 0 && time_.now() < first_clock_seen_ + kHistorySettles) return;
    next_tick_ = clocks_.front().first;
  }
  for (;;) {
    const Tick k = *next_tick_;
    if (finished_at_ && k > *finished_at_) break;
    if (complete(k)) {
      record(k);
    } else {
      // Given up only when much later ticks are complete, or the world finished long ago.
      const TickClock* clock = find(clocks_, k);
      const bool waited = clock == nullptr || time_.now() >= clock->seen + kGiveUpSeconds;
      const bool later_complete = waited && complete(k + kGiveUpAfter);
      const bool grace_over =
          finished_at_ && time_.now() >= finished_seen_ + config_.finish_grace;
      // A skipped tick is reported as missed by the recorder when the next one is recorded.
      if (!later_complete && !grace_over) break;
    }
    *next_tick_ = k + 1;
    forget_before(clocks_, k + 1);
    forget_before(truth_, k + 1);
  }
  check_end();
}

void MonitorNode::check_end() {
  if (!finished_at_ || state_ != State::recording) return;
  if (last_recorded_ >= *finished_at_ || time_.now() >= finished_seen_ + config_.finish_grace) {
    state_ = State::finished;
    ended_at_ = time_.now();
  }
}

void MonitorNode::progress() {
  const double now = time_.now();
  if (!recorder_ || now < last_progress_ + config_.progress_period) return;
  const Scenario& s = mission_->mission.scenario;
  const double wall = now - last_progress_;
  const double sim = s.time_of(last_recorded_ - progress_tick_);
  last_progress_ = now;
  progress_tick_ = last_recorded_;
  char line[200];
  std::snprintf(line, sizeof line,
                "t = %7.1f s   x%.1f real time   tau so far %.1f s   UAVs alive %zu/%zu",
                s.time_of(last_recorded_), wall > 0 ? sim / wall : 0.0,
                recorder_->tau_so_far(last_recorded_), uavs_alive_, s.uavs.size());
  log_.write(Level::progress, line);
}

void MonitorNode::poll() {
  if (state_ != State::recording) return;
  advance();
  progress();
}

double MonitorNode::next_poll() const {
  if (state_ != State::recording) return kNever;
  double next = last_progress_ + config_.progress_period;
  if (finished_at_) next = std::min(next, finished_seen_ + config_.finish_grace);
  // An incomplete tick is given up after kGiveUpSeconds; the first tick is chosen after
  // kHistorySettles.
  if (!clocks_.empty()) next = std::min(next, clocks_.front().second.seen + kGiveUpSeconds);
  if (!next_tick_ && !clocks_.empty()) next = std::min(next, first_clock_seen_ + kHistorySettles);
  return next;
}

void MonitorNode::stop() {
  if (state_ == State::recording) advance();
  state_ = State::finished;
  if (!ended_at_) ended_at_ = time_.now();
  commit_checkpoint(true);
}

// A monitor restarted into the folder of one that crashed: what that one committed is replayed
// into the statistics as if it had been received, and recording goes on after its last tick.
void MonitorNode::resume_from_checkpoint() {
  std::optional<Checkpoint> earlier;
  try {
    earlier = read_checkpoint(config_.checkpoint);
  } catch (const std::exception& e) {
    log_.warning(std::string("cannot read the checkpoint: ") + e.what() + "; starting afresh");
  }
  const bool same = earlier && earlier->mission_id == mission_->mission_id && !earlier->ticks.empty();
  if (same) {
    for (const CheckpointTick& t : earlier->ticks) take(t.tick, t.truth, t.states);
    const CheckpointSummary& s = earlier->summary;
    // Into the existing accounts: the clock's and the truth's are held by reference.
    for (const auto& [name, account] : s.topics) topics_[name] = account;
    if (const auto it = s.counters.find("barrier_timeouts"); it != s.counters.end()) {
      barrier_timeouts_ = static_cast<std::uint64_t>(it->second);
    }
    if (const auto it = s.counters.find("worst_state_age_s"); it != s.counters.end()) {
      worst_state_age_ = it->second;
    }
    const auto before = s.counters.find("monitor_restarts");
    restarts_ = (before != s.counters.end() ? static_cast<std::uint64_t>(before->second) : 0) + 1;
    resumed_up_to_ = last_recorded_;
    log_.info("resumed from the checkpoint: " + std::to_string(earlier->ticks.size()) +
              " ticks recorded up to t = " +
              std::to_string(mission_->mission.scenario.time_of(last_recorded_)) + " s");
  }
  try {
    checkpoint_.emplace(config_.checkpoint, mission_->mission_id, same);
  } catch (const std::exception& e) {
    log_.warning(std::string("no checkpoint: ") + e.what());
  }
  last_commit_ = time_.now();
}

CheckpointSummary MonitorNode::summary() const {
  CheckpointSummary s;
  s.topics = topics_;
  s.counters["barrier_timeouts"] = static_cast<double>(barrier_timeouts_);
  s.counters["worst_state_age_s"] = worst_state_age_;
  if (restarts_ > 0) s.counters["monitor_restarts"] = static_cast<double>(restarts_);
  return s;
}

// Commits what was written to the checkpoint every `checkpoint_period` and every few dozen
// ticks (lockstep runs thousands a second), so that a crash loses at most that.
void MonitorNode::commit_checkpoint(bool now) {
  if (!checkpoint_) return;
  constexpr Tick kTicksPerCommit = 64;
  if (!now) {
    ++uncommitted_;
    if (uncommitted_ < kTicksPerCommit && time_.now() < last_commit_ + config_.checkpoint_period) {
      return;
    }
  }
  try {
    checkpoint_->commit(summary());
  } catch (const std::exception& e) {
    log_.warning(std::string("the checkpoint stops: ") + e.what());
    checkpoint_.reset();
  }
  uncommitted_ = 0;
  last_commit_ = time_.now();
}

int MonitorNode::exit_status() const { return recorder_ ? kExitOk : kExitFailure; }

std::optional<MissionReport> MonitorNode::report(double wall_seconds) {
  if (!recorder_) return std::nullopt;
  MissionReport report = recorder_->finish(last_recorded_, config_.runner);
  for (const auto& [name, account] : topics_) report.topics[name] = account;
  const Scenario& s = mission_->mission.scenario;
  const double period = report.observed_to - report.observed_from;
  // Each UAV publishes a snapshot every snapshot_interval ticks.
  const double snapshot_period = static_cast<double>(snapshot_interval(s)) * s.dt;
  report.topics["team_belief"].expected =
      static_cast<std::int64_t>(s.uavs.size()) *
      static_cast<std::int64_t>(std::floor(period / snapshot_period));
  const auto count_dropped = [&](const char* topic, const std::unique_ptr<bus::Reader>& r) {
    if (!r) return;
    for (const auto& [why, n] : r->dropped()) report.topics[topic].dropped_malformed += n;
  };
  count_dropped("clock", clock_reader_);
  count_dropped("target_truth", truth_reader_);
  count_dropped("uav_state", state_reader_);
  count_dropped("team_belief", belief_reader_);
  for (const auto& [to, snapshot] : newest_links_) {
    for (const LinkReceipt& receipt : snapshot.links) report.links.push_back(link_report(receipt, to, s.dt));
  }
  std::sort(report.links.begin(), report.links.end(), [](const LinkReport& a, const LinkReport& b) {
    return a.from != b.from ? a.from < b.from : a.to < b.to;
  });
  report.counters["barrier_timeouts"] = static_cast<double>(barrier_timeouts_);
  report.counters["worst_state_age_s"] = worst_state_age_;
  report.counters["wall_time_s"] = wall_seconds;
  // A report merged from a crashed monitor's checkpoint says so; what it lost is in ticks_missed.
  if (restarts_ > 0) report.counters["monitor_restarts"] = static_cast<double>(restarts_);
  // How it ended: the world's last clock, or an earlier one, or none (the monitor was stopped).
  const Tick last = trust_->last_tick();
  report.end.complete = finished_at_ && *finished_at_ == last;
  report.end.by = !finished_at_ ? "monitor_stopped" : *finished_at_ == last ? "world" : "world_stopped";
  Counts own = dropped_;
  for (const auto* r : {&clock_reader_, &truth_reader_, &state_reader_, &belief_reader_}) {
    if (!*r) continue;
    for (const auto& [why, n] : (*r)->dropped()) own[std::string(reason::kMalformed) + ": " + why] += n;
  }
  if (!own.empty()) report.dropped["monitor"] = own;
  if (!world_dropped_.empty()) report.dropped["world"] = world_dropped_;
  for (const auto& [id, counts] : uav_dropped_) {
    if (!counts.empty()) report.dropped["uav" + std::to_string(id)] = counts;
  }
  for (const auto& [id, counts] : uav_faults_) {
    if (!counts.empty()) report.faults["uav" + std::to_string(id)] = counts;
  }
  return report;
}

}  // namespace uavcov::nodes
