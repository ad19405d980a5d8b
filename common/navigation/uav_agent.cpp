#include "uav_agent.hpp"

#include "algorithm_registry.hpp"
#include "collision_avoidance.hpp"
#include "camera.hpp"
#include "counter_rng.hpp"
#include "guidance.hpp"
#include "kinematics.hpp"
#include "uncertainty.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavcov {

namespace {

// Samples a likely search keeps: enough that a 14 m block of the share holds tens of them.
constexpr int kLikelySamples = 500;

// The ids of UavAgent::selection_problem's rows for UAV `self` (so of the rollout problem made
// from it), in their order: without building the problem.
std::vector<UavId> problem_ids(UavId self, const std::vector<UavState>& team) {
  std::vector<UavId> ids{self};
  for (const UavState& other : team) {
    if (other.uav != self) ids.push_back(other.uav);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

const UavSpec& roster_entry(const Scenario& s, UavId id) {
  for (const UavSpec& u : s.uavs) {
    if (u.id == id) return u;
  }
  throw std::invalid_argument("UAV id " + std::to_string(id) + " is not in the mission roster");
}

}  // namespace

UavAgent::UavAgent(const Mission& mission, UavId id, const AgentOptions& options)
    : mission_(mission),
      id_(id),
      vmax_(options.vmax.value_or(mission.scenario.uav.vmax)),
      umax_(options.umax.value_or(mission.scenario.uav.umax)),
      belief_(mission) {
  const Scenario& s = mission_.scenario;
  const UavSpec& spec = roster_entry(s, id);
  state_.uav = id;
  state_.tick = 0;
  state_.time = 0.0;
  state_.position = spec.position;
  state_.heading = Vec2(std::cos(spec.heading), std::sin(spec.heading));
  state_.mode = UavMode::idle;
  if (s.algorithm == Algorithm::coverage_path) {
    const int count = static_cast<int>(s.uavs.size());
    const auto index = static_cast<int>(&spec - s.uavs.data());
    const double radius = footprint_radius(s.camera);
    const double spacing = s.coverage_path.lane_spacing > 0.0 ? s.coverage_path.lane_spacing
                                                              : 2.0 * radius;
    const double margin = s.coverage_path.margin > 0.0 ? s.coverage_path.margin : radius;
    coverage_.emplace(boustrophedon(coverage_strip(s.region, index, count), spacing, margin),
                      // A waypoint counts as reached within one step of flight.
                      std::max(vmax_ * s.dt, 0.5));
    state_.mode = UavMode::coverage;
  }
  searches_ = !s.estimation.paths_known && s.algorithm != Algorithm::coverage_path;
  // The footprint on flat ground: the agent holds no terrain, and only what the mission briefing
  // carries may shape a decision (or a distributed UAV would plan another search than the
  // in-process one). Over high ground the true footprint is smaller and the lanes leave gaps.
  search_radius_ = footprint_radius(s.camera);
  team_search_ = searches_ && s.algorithm != Algorithm::single_uav &&
                 s.estimation.search != SearchMode::alone;
  likely_ = searches_ && s.estimation.search == SearchMode::likely;
  front_ = searches_ && (s.estimation.search == SearchMode::front || likely_);
  if (front_ && !likely_) {
    reach_.assign(belief_.size(), ReachableSet(s.region, reachable_cell(search_radius_, s.region)));
    for (std::size_t j = 0; j < belief_.size(); ++j) reset_reach(j);
  }
}

UavState UavAgent::initial_state() const {
  UavState s = state_;
  s.observed.clear();
  return s;
}

int UavAgent::merge_snapshot(const BeliefSnapshot& snapshot, double up_to_time) {
  if (snapshot.uav == id_) return 0;
  return belief_.merge(snapshot, up_to_time);
}

BeliefSnapshot UavAgent::snapshot() const { return belief_.snapshot(id_, state_.time); }

bool UavAgent::pursuit_surveyed() const {
  const int index = belief_.index_of(state_.pursuit);
  return index < 0 || belief_.last_seen_at(static_cast<std::size_t>(index)) > state_.pursuit_since;
}

bool UavAgent::teammate_committed(const UavState& teammate) const {
  if (teammate.pursuit == kNoTarget) return false;
  const int index = belief_.index_of(teammate.pursuit);
  return index >= 0 &&
         belief_.last_seen_at(static_cast<std::size_t>(index)) <= teammate.pursuit_since;
}

bool UavAgent::pursuit_conflicts(const std::vector<UavState>& team) const {
  // Messages cross in flight, so two UAVs can pick the same target in the same tick; the one
  // that chose later (or, at the same time, has the larger id) lets it go.
  for (const UavState& other : team) {
    if (other.uav == id_ || other.pursuit != state_.pursuit || !teammate_committed(other)) continue;
    if (other.pursuit_since < state_.pursuit_since ||
        (other.pursuit_since == state_.pursuit_since && other.uav < id_))
      return true;
  }
  return false;
}

SelectionProblem UavAgent::selection_problem(double time,
                                             const std::vector<UavState>& team) const {
  const Scenario& s = mission_.scenario;
  SelectionProblem problem;
  problem.self = id_;
  problem.uavs.push_back({id_, state_.position, kNoTarget});
  for (const UavState& other : team) {
    if (other.uav == id_) continue;
    problem.uavs.push_back(
        {other.uav, other.position, teammate_committed(other) ? other.pursuit : kNoTarget});
  }
  // A deterministic row order whatever order the team arrived in.
  std::sort(problem.uavs.begin(), problem.uavs.end(),
            [](const UavView& a, const UavView& b) { return a.id < b.id; });
  problem.targets.reserve(belief_.size());
  for (std::size_t j = 0; j < belief_.size(); ++j) {
    const double since = time - belief_.last_seen_at(j);
    // Seen in this tick or the previous one (by anyone): in view, not worth pursuing. The
    // briefing (observer 0) is not a sighting.
    const bool in_view = belief_.entry_at(j).observer != 0 && since <= 1.5 * s.dt;
    problem.targets.push_back(
        {belief_.id_at(j), belief_.predict_at(j, time), beta(s.uncertainty, since), !in_view});
  }
  return problem;
}

TargetId UavAgent::select(double time, const std::vector<UavState>& team) const {
  const Scenario& s = mission_.scenario;
  const AlgorithmEntry& algorithm = algorithm_entry(s.algorithm);
  if (algorithm.select == nullptr) return kNoTarget;
  const SelectionProblem problem = selection_problem(time, team);
  return algorithm.select({s, belief_, state_, team, problem, time, vmax_, umax_, partition_});
}

void UavAgent::agree_partition(double time, Tick tick, const std::vector<UavState>& team) {
  const UavId proposer = partition_proposer(id_, team);
  if (proposer != id_) {
    state_.partition.clear();
    split_team_.clear();
    for (const UavState& other : team) {
      if (other.uav == proposer && other.partition.size() == belief_.size()) {
        partition_ = other.partition;
      }
    }
    return;
  }
  // This UAV proposes: what it sent for this tick is what the team adopts now.
  if (state_.partition.size() == belief_.size()) partition_ = state_.partition;
  // Between proposals the split sent last stands, unless the team is another than the one it
  // was made for (a UAV joined or was lost, or this UAV has just become the proposer): then it
  // splits at once. Checked before the problem is built, which most ticks do not need.
  std::vector<UavId> ids = problem_ids(id_, team);
  if (ids == split_team_ && !proposal_due(tick, mission_.scenario.dt)) return;
  const RolloutProblem problem =
      make_rollout_problem(mission_.scenario, belief_, state_, team,
                           selection_problem(time, team), time, vmax_, umax_);
  split_team_ = std::move(ids);
  state_.partition =
      partition_owners(propose_partition(problem, partition_rows(partition_, problem)), problem);
}

SearchFollower UavAgent::plan_search(TargetId target, double time, bool helper) const {
  const auto index = static_cast<std::size_t>(belief_.index_of(target));
  // The searcher starts where the target is predicted now (it went straight on); a helper where
  // it was last seen, the centre of the set it can have reached by turning (the prediction's mean
  // keeps following the velocity of the last sighting).
  const Vec2 centre = belief_.predict_at(index, helper ? belief_.last_seen_at(index) : time);
  // Arrival radius as the coverage baseline's: one step of flight; a waypoint inside the turning
  // circle is passed within half the footprint (search_pattern.hpp).
  const double arrive = std::max(vmax_ * mission_.scenario.dt, 0.5);
  return SearchFollower(expanding_search(centre, belief_.covariance_at(index, time), search_radius_,
                                         mission_.scenario.region, state_.heading),
                        arrive, umax_ > 0.0 ? vmax_ / umax_ : 0.0, 0.5 * search_radius_);
}

const ReachableSet* UavAgent::reachable(TargetId target) const {
  const int index = belief_.index_of(target);
  return front_ && !likely_ && index >= 0 ? &reach_[static_cast<std::size_t>(index)] : nullptr;
}

const SearchParticles* UavAgent::likely(TargetId target) const {
  const auto found = likely_sets_.find(target);
  return found == likely_sets_.end() ? nullptr : &found->second.particles;
}

void UavAgent::log_footprints(double time, Tick tick, const std::vector<UavState>& team) {
  double oldest = time;
  for (std::size_t j = 0; j < belief_.size(); ++j) oldest = std::min(oldest, belief_.last_seen_at(j));
  while (!footprints_.empty() && footprints_.front().time <= oldest) footprints_.pop_front();
  // One footprint a particle step: the UAV flies 0.5 m of its 2R-wide footprint meanwhile.
  const auto every = std::max<Tick>(
      1, static_cast<Tick>(std::lround(SearchParticles::Motion{}.step / mission_.scenario.dt)));
  if (tick % every != 0) return;
  Footprints now{time, {state_.position}};
  for (const UavState& other : team) {
    if (other.uav != id_) now.centres.push_back(other.position);
  }
  footprints_.push_back(std::move(now));
}

const SearchParticles& UavAgent::likely_now(TargetId target, double time) {
  const auto index = static_cast<std::size_t>(belief_.index_of(target));
  const double seen = belief_.last_seen_at(index);
  Likely& set = likely_sets_[target];
  if (!set.started || set.particles.since() != seen) {
    set.started = true;
    set.particles = SearchParticles(mission_.scenario.region, kLikelySamples);
    set.particles.reset(belief_.predict_at(index, seen), belief_.entry_at(index).measurement.velocity,
                        mission_.scenario.estimation.speed_error, seen,
                        hash_counter(target, {std::bit_cast<std::uint64_t>(seen)}));
    set.logged_to = seen;
  }
  for (const Footprints& f : footprints_) {
    if (f.time <= set.logged_to) continue;
    set.particles.advance_to(f.time);
    for (const Vec2& c : f.centres) set.particles.clear(c, search_radius_);
    set.logged_to = f.time;
  }
  set.particles.advance_to(time);
  return set.particles;
}

void UavAgent::reset_reach(std::size_t index) {
  const double seen = belief_.last_seen_at(index);
  // The paper's section 3: a target keeps about its speed, which is measured within epsilon.
  reach_[index].reset(belief_.predict_at(index, seen), seen,
                      belief_.speed_bound_at(index) + mission_.scenario.estimation.speed_error);
}

void UavAgent::update_reach(double time, const std::vector<UavState>& team) {
  for (std::size_t j = 0; j < reach_.size(); ++j) {
    ReachableSet& set = reach_[j];
    if (belief_.last_seen_at(j) != set.since()) reset_reach(j);
    set.grow_to(time);
    // The footprints of this tick: a target inside one would be in that frame, and a sighting
    // the state channel brings only next tick resets the set then.
    set.clear(state_.position, search_radius_);
    for (const UavState& other : team) {
      if (other.uav != id_) set.clear(other.position, search_radius_);
    }
    if (set.empty()) set.refill(time, 1.5 * set.speed());
  }
}

Vec2 UavAgent::front_aim(Search& search, double time, const std::vector<UavState>& team) {
  Vec2 aim = search.follower.target(state_.position, state_.heading);
  if (!search.follower.finished()) return aim;
  // The goal is reached (or none yet): the next. Held until reached, as a goal chosen afresh every
  // tick is given up as soon as the footprint starts to clear it.
  const auto index = static_cast<std::size_t>(belief_.index_of(search.target));
  std::vector<FrontSearcher> party{{id_, state_.position}};
  if (const auto named = parties_.find(search.target); named != parties_.end()) {
    for (const UavState& other : team) {
      if (other.uav != id_ && std::count(named->second.begin(), named->second.end(), other.uav) != 0)
        party.push_back({other.uav, other.position});
    }
  }
  const double block = search_spacing(search_radius_);
  std::optional<Vec2> goal;
  if (likely_) {
    const SearchParticles& particles = likely_now(search.target, time);
    const RegionSpec& region = mission_.scenario.region;
    goal = likely_goal(particles, region, id_, party, block);
    if (!goal && party.size() > 1) goal = likely_goal(particles, region, id_, {party.front()}, block);
  } else {
    goal = front_goal(reach_[index], id_, party, block);
    // The partner holds all that is left: sweep it too rather than wait.
    if (!goal && party.size() > 1) goal = front_goal(reach_[index], id_, {party.front()}, block);
  }
  SearchPattern leg;
  leg.spacing = block;
  leg.waypoints = {goal.value_or(belief_.predict_at(index, time))};
  // Reached once the footprint is well over it (within R / 2, so the block is in view).
  search.follower = SearchFollower(std::move(leg), 0.5 * search_radius_,
                                   umax_ > 0.0 ? vmax_ / umax_ : 0.0, 0.5 * search_radius_);
  return search.follower.target(state_.position, state_.heading);
}

void UavAgent::update_search(double time) {
  // The search ends with the pursuit: the target was seen (by anyone) or a teammate took it.
  if (search_ && search_->target != state_.pursuit) search_.reset();
  if (state_.pursuit == kNoTarget) return;
  const auto index = static_cast<std::size_t>(belief_.index_of(state_.pursuit));
  const Vec2 predicted = belief_.predict_at(index, time);
  if (!search_) {
    // Lost: the prediction is well inside the footprint (half its radius) and the target is not
    // in view, or it would have been surveyed and released above.
    if ((predicted - state_.position).norm() <= 0.5 * search_radius_) {
      search_.emplace(Search{state_.pursuit, front_ ? SearchFollower(SearchPattern{}, 0.0)
                                                    : plan_search(state_.pursuit, time, false)});
    }
  } else if (!front_ && search_->follower.finished()) {
    // The pattern covered the region and missed a moving target: start again from where it is
    // predicted now, with the covariance grown since.
    search_->follower = plan_search(state_.pursuit, time, false);
  }
}

void UavAgent::update_help(double time, const SearchTeamMember& sent,
                           const std::vector<UavState>& team) {
  std::vector<SearchTeamMember> members{sent};
  for (const UavState& other : team) {
    if (other.uav == id_) continue;
    members.push_back({other.uav, other.position, other.mode == UavMode::searching, other.pursuit});
  }
  // How long each searcher has searched, from the first state that showed its search.
  std::map<UavId, std::pair<TargetId, double>> searches;
  for (SearchTeamMember& m : members) {
    if (!m.searching || m.pursuit == kNoTarget) continue;
    const auto known = team_searches_.find(m.id);
    const double since =
        known != team_searches_.end() && known->second.first == m.pursuit ? known->second.second : time;
    searches[m.id] = {m.pursuit, since};
    m.searched_for = time - since;
  }
  team_searches_ = std::move(searches);
  std::vector<SearchTargetView> targets;
  targets.reserve(belief_.size());
  for (std::size_t j = 0; j < belief_.size(); ++j) {
    targets.push_back({belief_.id_at(j), belief_.predict_at(j, time), time - belief_.last_seen_at(j)});
  }
  const double bound = mission_.scenario.estimation.help_age;
  const double help_age = bound > 0.0 ? bound : std::numeric_limits<double>::infinity();
  // The likely search: a helper joins at once when the lost target had gone unseen so long that
  // the prediction can be off (epsilon per second, the briefing's bound) by more than half the
  // footprint, the loss rule's margin; a fresher loss is mostly found near the prediction within
  // seconds, as with `team` (docs/results.md, "The likely search").
  const double eps = mission_.scenario.estimation.speed_error;
  const double stale_after = likely_ && eps > 0.0 ? 0.5 * search_radius_ / eps
                                                  : std::numeric_limits<double>::infinity();
  const std::vector<SearchHelp> help =
      assign_search_help(members, targets, help_age, kSearchHelpAfter, stale_after);
  parties_.clear();
  for (const SearchHelp& h : help) parties_[h.target] = {h.searcher, h.helper};
  const auto mine = std::find_if(help.begin(), help.end(),
                                 [&](const SearchHelp& h) { return h.helper == id_; });
  if (mine == help.end()) {
    help_.reset();
    return;
  }
  if (help_ && help_->target != mine->target) help_.reset();
  if (!help_) {
    // The helper leaves its own pursuit to the rest of the team for the time it helps.
    state_.pursuit = kNoTarget;
    search_.reset();
    help_.emplace(Search{mine->target, front_ ? SearchFollower(SearchPattern{}, 0.0)
                                              : plan_search(mine->target, time, true)});
  } else if (!front_ && help_->follower.finished()) {
    help_->follower = plan_search(mine->target, time, true);
  }
}

UavState UavAgent::step(const CameraFrame& frame, const std::vector<UavState>& team) {
  return advance(frame, team);
}

const UavState& UavAgent::advance(const CameraFrame& frame, const std::vector<UavState>& team) {
  const Scenario& s = mission_.scenario;
  const double time = frame.time;
  const bool shares = s.algorithm != Algorithm::single_uav;
  // This UAV as its state of this tick told the team (before this step changes it).
  const SearchTeamMember sent{id_, state_.position, state_.mode == UavMode::searching,
                              state_.pursuit};

  std::vector<const UavState*>& teammates = teammates_;
  teammates.clear();
  for (const UavState& other : team) {
    if (other.uav != id_) teammates.push_back(&other);
  }
  std::sort(teammates.begin(), teammates.end(),
            [](const UavState* a, const UavState* b) { return a->uav < b->uav; });
  if (shares) {
    for (const UavState* other : teammates) {
      for (const Observation& o : other->observed) belief_.merge(o, other->uav);
    }
  }
  for (const Observation& o : frame.seen) belief_.merge(o, id_);
  if (likely_) {
    log_footprints(time, frame.tick, team);
  } else if (front_) {
    update_reach(time, team);
  }

  // Keep the pursuit target until it is surveyed (by anyone, when the team shares).
  if (state_.pursuit != kNoTarget && (pursuit_surveyed() || pursuit_conflicts(team))) {
    state_.pursuit = kNoTarget;
  }
  if (s.algorithm == Algorithm::rollout) agree_partition(time, frame.tick, team);
  if (team_search_) update_help(time, sent, team);
  if (state_.pursuit == kNoTarget && !coverage_ && !help_) {
    state_.pursuit = select(time, team);
    state_.pursuit_since = time;
  }

  if (searches_ && !help_) update_search(time);
  if (likely_) {
    // Samples only for what this UAV searches for; a search taken up again replays the log.
    std::erase_if(likely_sets_, [&](const auto& entry) {
      return !(search_ && search_->target == entry.first) && !(help_ && help_->target == entry.first);
    });
  }

  Vec2 aim = state_.position;
  bool steering = false;
  UavMode mode = UavMode::idle;
  if (help_ || search_) {
    if (front_) {
      aim = front_aim(help_ ? *help_ : *search_, time, team);
    } else {
      aim = (help_ ? help_->follower : search_->follower).target(state_.position, state_.heading);
    }
    steering = true;
    mode = UavMode::searching;
  } else if (coverage_) {
    aim = coverage_->target(state_.position);
    steering = true;
    mode = UavMode::coverage;
  } else if (state_.pursuit != kNoTarget) {
    const auto j = static_cast<std::size_t>(belief_.index_of(state_.pursuit));
    const AimFunction aim_for = algorithm_entry(s.algorithm).aim;
    aim = aim_for ? aim_for(s, belief_, j, state_, time, vmax_, umax_) : belief_.predict_at(j, time);
    steering = true;
    mode = UavMode::pursuing;
  }

  ControlInput control;
  if (steering) {
    control = sliding_mode_step(state_.heading, aim - state_.position, vmax_, umax_, s.dt);
  }
  std::vector<UavView>& views = views_;
  views.clear();
  const bool keep_apart = shares && s.uav.avoidance == AvoidanceMode::keep_apart;
  // Teammates fly at the briefed limits unless a flag made this UAV faster or slower to turn.
  const double team_vmax = std::max(vmax_, s.uav.vmax), team_umax = std::min(umax_, s.uav.umax);
  const double hold_within = keep_apart_trigger(s.uav.d_safe, team_vmax, s.dt);
  const double yield_within =
      keep_apart ? keep_apart_yield_distance(s.uav.d_safe, team_vmax, team_umax, s.dt)
                 : s.uav.d_safe;
  if (shares) {
    for (const UavState* other : teammates) views.push_back({other->uav, other->position, 0});
    const YieldDecision yield = collision_rule(id_, state_.position, views, yield_within);
    if (yield.yield) {
      mode = UavMode::avoiding;
      if (s.uav.avoidance == AvoidanceMode::hold) {
        control = {};
      } else {
        control = sliding_mode_step(state_.heading, yield.away, vmax_, umax_, s.dt);
      }
    }
  }
  control = constrain(control, state_.heading, vmax_, umax_);
  UnicycleState next = integrate({state_.position, state_.heading}, control, s.dt);
  if (keep_apart && closes_in(id_, state_.position, next.position, views, hold_within)) {
    // Hold position (the turn goes on) rather than close in on a teammate this near.
    control.speed = 0.0;
    next = integrate({state_.position, state_.heading}, control, s.dt);
    mode = UavMode::avoiding;
  }

  state_.turn_rate = signed_turn_rate(state_.heading, control.turn);  // about the old heading
  state_.tick = frame.tick + 1;
  state_.time = s.time_of(state_.tick);
  state_.position = next.position;
  state_.heading = next.heading;
  state_.speed = control.speed;
  state_.mode = mode;
  state_.observed = frame.seen;
  return state_;
}

}  // namespace uavcov
