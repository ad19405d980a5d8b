#pragma once
// What a UAV receives from its teammates, as its decisions see it: the scenario's link model
// (common/model/link_model.hpp) applied where a teammate's state reaches the UAV, the states it
// holds back for their latency, the staleness limit, dead reckoning, and the measured delivery
// of every directed link into this UAV (counts, sequence gaps, ages), which rides in the belief
// snapshots to the monitor's links table. Lockstep and real time use it alike.
#include "link_model.hpp"
#include "messages.hpp"
#include "scenario.hpp"

#include <map>
#include <optional>
#include <vector>

namespace uavcov::nodes {

class TeamInbox {
 public:
  TeamInbox(const Scenario& scenario, UavId self);

  // Whether the scenario has a comm: section (without one, every state is delivered at once and
  // only measured: the paper's perfect links).
  bool modelled() const { return model_.has_value(); }

  // A teammate's state reached this UAV at its tick `now`: in lockstep inside clock `now`, in
  // real time on receipt (`now` is the newest tick the UAV has a frame of). `own` is this UAV's
  // position (the geometry of the range model). Returns false when the link model lost it; a
  // delivered state is held for its latency, counted from `now`.
  bool offer(const UavState& state, Tick now, const Vec2& own);
  // A teammate's belief snapshot: whether the link model lets it through.
  bool offer_snapshot(const BeliefSnapshot& snapshot, const Vec2& own);

  // This UAV's tick k: the held states that are due come in, every link's age and outage are
  // counted, and the team is returned as the decisions should see it: each teammate's newest
  // state no older than max_age (flown forward to tick k with dead reckoning), carrying the
  // sightings of every state of it delivered since the last call. Call once per tick stepped.
  // The team is the inbox's own buffer (reused from tick to tick), valid until the next call.
  // Without a link model (!modelled()) it is empty: the links are only measured, and the
  // decisions take the states as they came.
  const std::vector<UavState>& team_at(Tick k);

  // A teammate that left (real time: liveliness lost; lockstep: missing from the clock): its
  // held states go; its counts stay.
  void forget(UavId id);
  // Whether a state of this teammate is held for the decisions (delivered and not forgotten;
  // team_at() still leaves it out once older than max_age).
  bool holds(UavId id) const;

  // What this UAV received from each teammate so far, by sender id.
  std::vector<LinkReceipt> receipts() const;

 private:
  // The newest kept sequence numbers seen (at most `kept`), to tell a state relayed twice from a
  // new one: a sorted vector whose oldest entries are dropped in batches, as they grow by one a
  // tick (a std::set's node per state cost an allocation and a free every tick).
  class SequenceWindow {
   public:
    // Whether `sequence` is new among the newest kept; it is then remembered (the oldest kept
    // forgotten beyond the kept count), exactly as a set trimmed to its newest kept would.
    bool insert(std::uint64_t sequence);

   private:
    std::vector<std::uint64_t> sorted_;
    std::size_t begin_ = 0;  // sorted_[begin_, end) are the ones kept
  };

  // A delivered state held for its latency.
  struct Held {
    Tick due = 0;
    UavState state;
  };

  struct Peer {
    std::optional<LinkChannel> channel;
    // By the tick they are due, in the order offered among equal ones. [0, held_count) are held;
    // the rest are spare slots, whose buffers the next offers reuse.
    std::vector<Held> held;
    std::size_t held_count = 0;
    std::optional<UavState> newest;         // newest delivered (by pose tick), without sightings
    std::vector<Observation> unmerged;      // sightings delivered, not handed on yet
    SequenceWindow offered;                 // recent sequence numbers seen (duplicates)
    LinkReceipt receipt;
    Tick last_news = -1;                    // own tick at which the newest state came
    bool news = false;
  };

  Peer& peer(UavId id);
  void deliver(Peer& p, const UavState& state);
  UavState flown_forward(const UavState& state, Tick to) const;

  double dt_;
  RegionSpec region_;
  CommSpec comm_;
  UavId self_;
  std::optional<LinkModel> model_;
  std::map<UavId, Peer> peers_;
  std::vector<UavState> team_;  // team_at's, kept for its buffers
};

}  // namespace uavcov::nodes
