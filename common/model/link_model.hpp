#pragma once
// The link model of the scenario's comm: section: whether a message from one UAV reaches
// another, and how many ticks late. Every decision is a pure function of (mission seed, tick,
// sender, receiver, distance) through the counter RNG, so a lossy `uavcov sim` and a lossy
// lockstep `uavcov run` lose the same messages whatever order they ask in.
#include "scenario.hpp"
#include "types.hpp"

#include <cstdint>
#include <optional>

namespace uavcov {

// What travels: a state and a belief snapshot of the same tick are separate packets, each with
// its own loss draws (the Gilbert-Elliott state of the link is shared).
enum class LinkTraffic : std::uint64_t { state = 0, snapshot = 1 };

class LinkModel {
 public:
  LinkModel(const CommSpec& spec, std::uint64_t mission_seed);

  // Gilbert-Elliott transition probabilities derived from the burst spec: P(good -> bad) and
  // P(bad -> good). Both 0 without bursts.
  double p_good_to_bad() const { return p_good_bad_; }
  double p_bad_to_good() const { return p_bad_good_; }

  // Whether the chain of link from -> to is in the bad state at `tick`. Pure: the chain starts
  // in its stationary distribution at tick 0 and takes one step per tick, each from its own
  // counter draw; LinkChannel caches the walk.
  bool bad_at(UavId from, UavId to, Tick tick) const;
  // One step of the chain: the state at `tick` from the state at tick - 1.
  bool step_chain(UavId from, UavId to, Tick tick, bool was_bad) const;
  bool initial_bad(UavId from, UavId to) const;

  // Received power in dBm at `distance` m (log_distance), before shadowing.
  double received_power_dbm(double distance) const;
  // Whether the distance lets the message through at `tick` (the range part alone).
  bool in_range(UavId from, UavId to, Tick tick, LinkTraffic what, double distance) const;
  // Whether the message survives the independent and the burst losses, given the chain state.
  bool survives_loss(UavId from, UavId to, Tick tick, LinkTraffic what, bool bad) const;
  // Ticks the message is held on top of the network: fixed plus a uniform jitter.
  Tick latency(UavId from, UavId to, Tick tick, LinkTraffic what) const;

  const CommSpec& spec() const { return spec_; }

 private:
  CommSpec spec_;
  std::uint64_t seed_;
  double p_good_bad_ = 0.0;
  double p_bad_good_ = 0.0;
};

// One directed link as its receiver sees it: the model plus the cached walk of its chain.
// Ask in nondecreasing tick order and each tick's chain step is drawn once; an earlier tick
// walks again from 0 (the same answer, only slower).
class LinkChannel {
 public:
  LinkChannel(const LinkModel& model, UavId from, UavId to)
      : model_(&model), from_(from), to_(to) {}

  // The tick at which the message sent at `tick` is delivered, or nothing when it is lost.
  std::optional<Tick> deliver(Tick tick, LinkTraffic what, double distance);
  bool bad_at(Tick tick);

 private:
  const LinkModel* model_;
  UavId from_;
  UavId to_;
  Tick chain_tick_ = -1;
  bool bad_ = false;
};

// Standard normal from one counter value (Box-Muller on two uniforms drawn from it).
double standard_normal_from(std::uint64_t bits);

}  // namespace uavcov
