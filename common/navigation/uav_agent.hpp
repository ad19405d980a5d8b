#pragma once
// One UAV's whole decision loop (Algorithms 1-3 and the coverage baseline), independent of how
// messages travel: the DDS executable and the in-process runner both call step() once a tick.
#include "belief.hpp"
#include "coverage_path.hpp"
#include "messages.hpp"
#include "mission.hpp"
#include "search_front.hpp"
#include "search_pattern.hpp"
#include "team_search.hpp"
#include "team_partition.hpp"

#include <deque>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace uavcov {

struct AgentOptions {
  // Flags may override the UAV's own limits (a slower airframe in a mixed team).
  std::optional<double> vmax;
  std::optional<double> umax;
};

class UavAgent {
 public:
  // @throws std::invalid_argument when `id` is not in the mission's roster.
  UavAgent(const Mission& mission, UavId id, const AgentOptions& options = {});

  UavId id() const { return id_; }
  // The state at tick 0: the roster pose, no pursuit target yet.
  UavState initial_state() const;

  // One tick. `frame` is this UAV's camera frame of tick k; `team` the latest states of the live
  // teammates (in lockstep exactly their tick-k states, which carry their frame-(k-1)
  // observations). Returns this UAV's state for tick k + 1, carrying frame k's observations.
  UavState step(const CameraFrame& frame, const std::vector<UavState>& team);
  // The same, the new state left in place (state()): a caller that copies it into a buffer of
  // its own (the node's loaned sample) allocates nothing for its sightings.
  const UavState& advance(const CameraFrame& frame, const std::vector<UavState>& team);

  // Applies a teammate's periodic snapshot; entries measured after up_to_time are left for the
  // state channel to deliver (see Belief::merge).
  int merge_snapshot(const BeliefSnapshot& snapshot, double up_to_time);
  BeliefSnapshot snapshot() const;
  const Belief& belief() const { return belief_; }
  const UavState& state() const { return state_; }
  // Rollout: the split of the targets this UAV plans inside, as adopted from the proposer's
  // latest state (team_partition.hpp); empty while none was heard.
  const std::vector<UavId>& agreed_partition() const { return partition_; }
  // The search under way (mode searching), if any.
  const SearchFollower* search() const { return search_ ? &search_->follower : nullptr; }
  // The teammate's lost target this UAV helps search for (mode searching, no pursuit), or
  // kNoTarget.
  TargetId helping() const { return help_ ? help_->target : kNoTarget; }
  // `search: front`: where this UAV believes the target can be (search_front.hpp); nullptr in
  // the other modes or for an unknown id.
  const ReachableSet* reachable(TargetId target) const;
  // `search: likely`: the samples of where the target this UAV searches for (or helps with) is
  // likely to be, as of the last goal chosen (search_front.hpp); nullptr when it searches for
  // nothing or in the other modes.
  const SearchParticles* likely(TargetId target) const;

 private:
  bool pursuit_surveyed() const;
  bool pursuit_conflicts(const std::vector<UavState>& team) const;
  SelectionProblem selection_problem(double time, const std::vector<UavState>& team) const;
  TargetId select(double time, const std::vector<UavState>& team) const;
  // Rollout: adopts the proposer's split of the targets, and makes the next one when this UAV
  // is the proposer (team_partition.hpp).
  void agree_partition(double time, Tick tick, const std::vector<UavState>& team);
  bool teammate_committed(const UavState& teammate) const;
  // With unknown paths: declares the pursuit target lost when the footprint is over its
  // prediction and the target is not there, and keeps the search pattern going.
  void update_search(double time);
  // With the team search: whether this UAV helps a teammate's search now (team_search.hpp),
  // decided from the team's states of this tick as they were sent (`sent`: this UAV's own), and
  // keeps the helper's pattern going.
  void update_help(double time, const SearchTeamMember& sent, const std::vector<UavState>& team);
  SearchFollower plan_search(TargetId target, double time, bool helper) const;
  // `search: front`: keeps every target's reachable set: a new sighting resets it, it grows to
  // `time`, and this tick's footprints of the whole team cut it back.
  void update_reach(double time, const std::vector<UavState>& team);
  void reset_reach(std::size_t index);
  // `search: likely`: notes this tick's footprints of the team once a particle step, and forgets
  // those older than every target's last sighting.
  void log_footprints(double time, Tick tick, const std::vector<UavState>& team);
  // The samples for `target`, from its last sighting and every footprint logged since.
  const SearchParticles& likely_now(TargetId target, double time);

  struct Search {
    TargetId target = 0;
    SearchFollower follower;
  };
  // `search: front`: the point to steer to in `search`: the goal chosen last until it is
  // reached, then the next (search_front.hpp), from this tick's team.
  Vec2 front_aim(Search& search, double time, const std::vector<UavState>& team);

  Mission mission_;
  UavId id_;
  double vmax_;
  double umax_;
  Belief belief_;
  UavState state_;
  std::optional<CoveragePathFollower> coverage_;
  bool searches_ = false;           // paths unknown: lost targets are searched for
  double search_radius_ = 0.0;      // footprint radius the search is planned with, m
  std::optional<Search> search_;
  bool team_search_ = false;        // teammates join a search (estimation.search: team)
  std::optional<Search> help_;      // the teammate's search this UAV helps (mode searching)
  bool front_ = false;              // estimation.search: front
  std::vector<ReachableSet> reach_;  // front: one per target, in belief order
  bool likely_ = false;             // estimation.search: likely (steers as the front does)
  // Likely: the team's footprint centres at particle steps since the oldest last sighting, so
  // that a search's samples start from the sighting without being kept for every target.
  struct Footprints {
    double time = 0.0;
    std::vector<Vec2> centres;
  };
  std::deque<Footprints> footprints_;
  struct Likely {
    SearchParticles particles;
    bool started = false;
    double logged_to = 0.0;  // the last footprint time applied
  };
  std::map<TargetId, Likely> likely_sets_;  // only the targets this UAV searches for
  // Front: the team's searches of this tick as assign_search_help named them: target ->
  // searcher and helper ids.
  std::map<TargetId, std::vector<UavId>> parties_;
  // Searches under way in the team as the states showed them: searcher -> (target, since when).
  std::map<UavId, std::pair<TargetId, double>> team_searches_;
  // The split adopted from the proposer (owner ids in target order; empty: none heard yet).
  std::vector<UavId> partition_;
  // As the proposer: the team (ids, ascending) its last split was made for; empty otherwise.
  std::vector<UavId> split_team_;
  // advance()'s scratch, kept for its capacity (two allocations a tick otherwise).
  std::vector<const UavState*> teammates_;
  std::vector<UavView> views_;
};

}  // namespace uavcov
