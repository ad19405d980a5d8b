#pragma once
// A UAV's belief about every target: the freshest measurement the team has, the prediction from
// it, and the UAV's own record of visits (what it believes, reported beside the ground truth).
#include "messages.hpp"
#include "mission.hpp"
#include "target_predictor.hpp"

#include <memory>
#include <vector>

namespace uavcov {

class Belief {
 public:
  explicit Belief(const Mission& mission);
  Belief(const Belief& other);
  Belief& operator=(const Belief& other);
  Belief(Belief&&) noexcept = default;
  Belief& operator=(Belief&&) noexcept = default;

  // Takes a measurement if it is newer than what the belief holds; at equal times the smaller
  // observer id wins, so the result does not depend on the order messages arrive in. Returns
  // whether the belief changed. Unknown target ids are ignored (and return false).
  bool merge(const Observation& measurement, UavId observer);
  // Takes the entries of a teammate's snapshot measured at or before up_to_time (lockstep passes
  // the time up to which the state channel has delivered, which keeps runs deterministic).
  int merge(const BeliefSnapshot& snapshot, double up_to_time);

  std::size_t size() const { return entries_.size(); }
  // Index of a target id, or -1.
  int index_of(TargetId target) const;
  TargetId id_at(std::size_t index) const { return entries_[index].entry.target; }
  double last_seen_at(std::size_t index) const { return entries_[index].entry.last_seen; }
  // Inline: the rollout planner calls it a million times a team4 mission.
  Vec2 predict_at(std::size_t index, double time) const {
    return entries_[index].predictor->predict(time);
  }
  // How fast that prediction moves at most, m/s.
  double speed_bound_at(std::size_t index) const { return entries_[index].predictor->speed_bound(); }
  // Covariance of that prediction (zero when the paths are known), m^2.
  Mat2 covariance_at(std::size_t index, double time) const;
  const TargetBeliefEntry& entry_at(std::size_t index) const { return entries_[index].entry; }

  BeliefSnapshot snapshot(UavId self, double time) const;

  // The visit record as this UAV believes it: a new visit starts when a measurement comes more
  // than `visit_gap` after the previous one.
  struct BelievedRecord {
    int visits = 0;
    double max_gap = 0.0;
  };
  const BelievedRecord& believed_at(std::size_t index) const { return entries_[index].record; }

 private:
  struct Slot {
    TargetBeliefEntry entry;
    std::unique_ptr<TargetPredictor> predictor;
    BelievedRecord record;
  };
  std::vector<Slot> entries_;  // sorted by target id
  double visit_gap_;
};

}  // namespace uavcov
