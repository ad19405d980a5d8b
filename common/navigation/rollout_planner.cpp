#include "rollout_planner.hpp"

#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavcov {

namespace {

// Fixed-point iterations of the intercept time: targets are several times slower than a UAV,
// so each one shrinks the error by that factor.
constexpr int kInterceptIterations = 12;
// Time between the checks for targets flown over on a leg of the played-out future: at 1 m/s a
// UAV moves far less than a footprint radius between two checks.
constexpr double kPassStep = 1.0;
// Planned reach: the footprint radius less this, so that a planned sighting happens.
constexpr double kReachMargin = 2.0;  // m
// Bound on the flights played out in one rollout, whatever the horizon and team size.
constexpr int kMaxEvents = 200;
// The base policy of the played-out future ranks a target by its age on arrival over the flight
// time plus this: a near target wins only when it is nearly as old, so UAVs do not dither
// between targets a few metres apart.
constexpr double kFlightOffset = 5.0;  // s
// Share of the mean final age in the rollout cost: it ranks candidates whose worst target
// nobody can reach sooner.
constexpr double kMeanWeight = 0.1;
// Partition cost: a leg of the tour between two targets is what is left of their distance once
// most of both footprints is used, plus a turn allowance; the way into the own targets counts
// less than a leg, so that a UAV keeps targets near it without that dominating the balance.
constexpr double kFootprintUse = 0.8;
constexpr double kTurnAllowance = 5.0;  // s at 1 m/s
constexpr double kWayInWeight = 0.5;
// Larger teams count less of each footprint: a tour of five or more targets turns at most of them
// and so flies further than a shuttle between two or three. With 0.8 the search gave two of
// team4's UAVs two corner targets each, which they kept in view while the other two flew tours
// of seven and nine targets that took 60-75 s, not the 45 s counted (seeds 1-10, median tau
// 86.1 -> 70.7 s with 0.3; 0.25 gave 74.3 s, 0.4 81.7 s). With two UAVs 0.3 was worse
// (figures 9 and 11: 56.2 -> 58.7 and 57.4 s).
constexpr double kTeamFootprintUse = 0.3;
// Two UAVs split the targets where they will be 10 s from now, as they drift while the UAVs get
// there, and weigh the way in 0.7 (figures 9 and 11, medians over seeds 1-10: 59.1 -> 56.2 s and
// 57.7 -> 56.2 s; 15-20 s ahead, or 0.9, was worse again). The same on team4 (4 UAVs) raised its
// median from 86 to 100 s: larger teams keep the split of the targets now and the weight 0.5.
constexpr double kPairWayInWeight = 0.7;
constexpr double kPairLookAhead = 10.0;  // s
// Local search passes of the partition (each pass tries every single move).
constexpr int kPartitionPasses = 20;

Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// One flight towards a fixed point q as the guidance law flies it: a turn of the direction of
// travel (the heading, or its opposite when q is behind) on the Umax circle, then straight.
struct Leg {
  Vec2 start = Vec2::Zero();
  Vec2 after_turn = Vec2::Zero();
  double turn_time = 0.0;
  double straight_time = 0.0;
  Vec2 end = Vec2::Zero();      // where the target at q comes within reach
  Vec2 direction{1.0, 0.0};     // direction of travel at the end
  double duration() const { return turn_time + straight_time; }
  Vec2 at(double t) const {     // position t after the start
    if (t <= turn_time) {
      return turn_time > 0.0 ? start + (after_turn - start) * (t / turn_time) : start;
    }
    if (straight_time <= 0.0) return end;
    return after_turn + (end - after_turn) * std::min(1.0, (t - turn_time) / straight_time);
  }
};

Leg plan_leg(const Vec2& position, const Vec2& heading, const Vec2& q,
             const RolloutLimits& limits) {
  Leg leg;
  leg.start = leg.after_turn = leg.end = position;
  const Vec2 a = q - position;
  const double d = a.norm();
  const Vec2 travel = heading.dot(a) >= 0.0 ? heading : Vec2(-heading);
  leg.direction = travel;
  if (d <= limits.reach) return leg;
  const double side = cross(travel, a) >= 0.0 ? 1.0 : -1.0;
  const double angle = std::atan2(std::abs(cross(travel, a)), travel.dot(a));  // <= pi / 2
  leg.turn_time = angle / limits.umax;
  const double radius = limits.vmax / limits.umax;
  // The chord of the Umax circle swept by the turn, at half the turn angle.
  leg.after_turn =
      position + 2.0 * radius * std::sin(0.5 * angle) * rotated(travel, side * 0.5 * angle);
  const Vec2 rest = q - leg.after_turn;
  const double rest_norm = rest.norm();
  if (rest_norm > 0.0) leg.direction = rest / rest_norm;
  const double straight = std::max(0.0, rest_norm - limits.reach);
  leg.straight_time = straight / limits.vmax;
  leg.end = leg.after_turn + leg.direction * straight;
  return leg;
}

// A leg towards a moving target: the intercept time found by fixed-point iteration.
Leg plan_leg_to(const Vec2& position, const Vec2& heading,
                const std::function<Vec2(double)>& predict, double now,
                const RolloutLimits& limits, Vec2* point) {
  double arrival = now;
  Vec2 q = predict(now);
  Leg leg = plan_leg(position, heading, q, limits);
  for (int i = 0; i < kInterceptIterations; ++i) {
    arrival = now + leg.duration();
    q = predict(arrival);
    leg = plan_leg(position, heading, q, limits);
  }
  if (point != nullptr) *point = q;
  return leg;
}

struct SimUav {
  Vec2 position;
  Vec2 heading;
  double time;
  int destination = -1;  // index into targets, -1: choosing
  bool done = false;
};

}  // namespace

Intercept intercept(const Vec2& position, const Vec2& heading,
                    const std::function<Vec2(double)>& predict, double now,
                    const RolloutLimits& limits) {
  Intercept out;
  const Leg leg = plan_leg_to(position, heading, predict, now, limits, &out.point);
  out.time = now + leg.duration();
  return out;
}

double rollout_cost(const RolloutProblem& problem, TargetId first,
                    const std::vector<int>& partition) {
  const RolloutLimits& limits = problem.limits;
  const double end = problem.time + limits.horizon;
  const std::size_t m = problem.targets.size();
  std::vector<double> seen(m);
  for (std::size_t k = 0; k < m; ++k) {
    // A target in view right now is being seen.
    seen[k] = problem.targets[k].eligible ? problem.targets[k].last_seen : problem.time;
  }
  double worst = 0.0;
  const auto index_of = [&](TargetId id) {
    for (std::size_t k = 0; k < m; ++k) {
      if (problem.targets[k].id == id) return static_cast<int>(k);
    }
    return -1;
  };
  std::vector<SimUav> uavs;
  uavs.reserve(problem.uavs.size());
  for (const RolloutUav& u : problem.uavs) {
    SimUav s{u.position, u.heading, problem.time};
    s.destination = index_of(u.id == problem.self ? first : u.committed);
    uavs.push_back(s);
  }
  const auto claimed = [&](int k, std::size_t by) {
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      if (i != by && !uavs[i].done && uavs[i].destination == k) return true;
    }
    return false;
  };
  const auto see = [&](std::size_t k, double t) {
    if (t <= seen[k]) return;
    worst = std::max(worst, t - seen[k]);
    seen[k] = t;
  };
  // Which rows own a part: those choose inside it, as select_rollout makes every UAV do.
  std::vector<bool> has_part(uavs.size(), false);
  for (const int owner : partition) {
    if (owner >= 0) has_part[static_cast<std::size_t>(owner)] = true;
  }
  for (int events = 0; events < kMaxEvents; ++events) {
    // The UAV that is free first moves next (ties: the smaller id, as the rows are sorted).
    std::size_t next = uavs.size();
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      if (!uavs[i].done && (next == uavs.size() || uavs[i].time < uavs[next].time)) next = i;
    }
    if (next == uavs.size()) break;
    SimUav& u = uavs[next];
    if (u.destination < 0) {
      // Base policy: the unclaimed target of the own part (any, without a part) of the largest
      // age on arrival per second of flight.
      double best = -std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < m; ++k) {
        if (claimed(static_cast<int>(k), next)) continue;
        if (has_part[next] && partition[k] != static_cast<int>(next)) continue;
        const Intercept x =
            intercept(u.position, u.heading, problem.targets[k].predict, u.time, limits);
        const double rank = (x.time - seen[k]) / (x.time - u.time + kFlightOffset);
        if (rank > best) {
          best = rank;
          u.destination = static_cast<int>(k);
        }
      }
      if (u.destination < 0) {
        u.done = true;
        continue;
      }
    }
    const auto k = static_cast<std::size_t>(u.destination);
    const Leg leg =
        plan_leg_to(u.position, u.heading, problem.targets[k].predict, u.time, limits, nullptr);
    const double stop = std::min(end, u.time + leg.duration());
    // Targets flown over on the way.
    for (double t = u.time + kPassStep; t < stop; t += kPassStep) {
      const Vec2 p = leg.at(t - u.time);
      for (std::size_t j = 0; j < m; ++j) {
        if (j != k && (problem.targets[j].predict(t) - p).norm() <= limits.reach) see(j, t);
      }
    }
    if (u.time + leg.duration() > end) {
      u.done = true;
      continue;
    }
    u.time += leg.duration();
    see(k, u.time);
    u.position = leg.end;
    u.heading = leg.direction;
    u.destination = -1;
    // A leg that cannot move time on (the target already within reach) must not repeat forever.
    if (leg.duration() <= 0.0) u.time += kPassStep;
  }
  double mean = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    worst = std::max(worst, end - seen[k]);
    mean += (end - seen[k]) / static_cast<double>(m);
  }
  return worst + kMeanWeight * mean;
}

namespace {

// The shortest closed tour through `points` (exact up to 7, else nearest neighbour and 2-opt),
// each leg costing max(0, d - 2 r footprint_use) + kTurnAllowance.
double tour_cost(const std::vector<Vec2>& points, double reach, double footprint_use) {
  const std::size_t n = points.size();
  if (n <= 1) return 0.0;
  // Every leg once: the permutations below read them up to 720 times each.
  std::vector<double> legs(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      legs[a * n + b] =
          std::max(0.0, (points[a] - points[b]).norm() - 2.0 * reach * footprint_use) +
          kTurnAllowance;
    }
  }
  const auto edge = [&](std::size_t a, std::size_t b) { return legs[a * n + b]; };
  const auto length = [&](const std::vector<std::size_t>& o) {
    double l = 0.0;
    for (std::size_t i = 0; i < o.size(); ++i) l += edge(o[i], o[(i + 1) % o.size()]);
    return l;
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  if (n <= 7) {
    double best = length(order);
    while (std::next_permutation(order.begin() + 1, order.end())) {
      best = std::min(best, length(order));
    }
    return best;
  }
  std::vector<std::size_t> tour{0};
  std::vector<bool> used(n, false);
  used[0] = true;
  while (tour.size() < n) {
    std::size_t best = n;
    for (std::size_t j = 0; j < n; ++j) {
      if (!used[j] && (best == n || edge(tour.back(), j) < edge(tour.back(), best))) best = j;
    }
    used[best] = true;
    tour.push_back(best);
  }
  for (bool improved = true; improved;) {
    improved = false;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      for (std::size_t k = i + 1; k < n; ++k) {
        std::vector<std::size_t> t = tour;
        std::reverse(t.begin() + static_cast<std::ptrdiff_t>(i),
                     t.begin() + static_cast<std::ptrdiff_t>(k) + 1);
        if (length(t) + 1e-9 < length(tour)) {
          tour = std::move(t);
          improved = true;
        }
      }
    }
  }
  return length(tour);
}

// The per-UAV costs of a partition, largest first, compared lexicographically (the largest,
// then the next largest, ...) with a tolerance so that rounding cannot make two UAVs disagree.
// Comparing only the largest and the total stalls with three or more UAVs: a move that relieves
// the second busiest UAV changes neither.
struct PartitionScore {
  std::vector<double> costs;  // sorted, largest first
  bool better_than(const PartitionScore& o) const {
    for (std::size_t i = 0; i < costs.size(); ++i) {
      if (costs[i] + 1e-9 < o.costs[i]) return true;
      if (costs[i] > o.costs[i] + 1e-9) return false;
    }
    return false;
  }
};

}  // namespace

std::vector<int> balanced_partition(const RolloutProblem& problem) {
  const std::size_t n = problem.uavs.size(), m = problem.targets.size();
  const double reach = problem.limits.reach;
  std::vector<Vec2> q(m);
  const bool pair = n == 2;
  const double at = problem.time + (pair ? kPairLookAhead : 0.0);
  const double way_in_weight = pair ? kPairWayInWeight : kWayInWeight;
  const double footprint_use = pair ? kFootprintUse : kTeamFootprintUse;
  for (std::size_t j = 0; j < m; ++j) q[j] = problem.targets[j].predict(at);
  // Start from the Voronoi cells (20) of Algorithm 3: nearest UAV, ties to the first row.
  std::vector<int> owner(m, n == 0 ? -1 : 0);
  if (n == 0) return owner;
  for (std::size_t j = 0; j < m; ++j) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (q[j] - problem.uavs[i].position).squaredNorm();
      if (d < best) {
        best = d;
        owner[j] = static_cast<int>(i);
      }
    }
  }
  // One UAV's cost under an assignment; a move changes only the two UAVs it involves, so only
  // those are recomputed (the tours dominate the planner's time).
  const auto part_cost = [&](const std::vector<int>& own, std::size_t i) {
    std::vector<Vec2> points;
    double way_in = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m; ++j) {
      if (own[j] != static_cast<int>(i)) continue;
      points.push_back(q[j]);
      way_in = std::min(way_in, std::max(0.0, (q[j] - problem.uavs[i].position).norm() - reach));
    }
    return points.empty() ? 0.0
                          : tour_cost(points, reach, footprint_use) + way_in_weight * way_in;
  };
  const auto score_of = [](std::vector<double> costs) {
    std::sort(costs.begin(), costs.end(), std::greater<>());
    return PartitionScore{std::move(costs)};
  };
  std::vector<double> costs(n);
  for (std::size_t i = 0; i < n; ++i) costs[i] = part_cost(owner, i);
  PartitionScore current = score_of(costs);
  for (int pass = 0; pass < kPartitionPasses; ++pass) {
    bool improved = false;
    for (std::size_t j = 0; j < m; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        const auto from = static_cast<std::size_t>(owner[j]);
        if (from == i) continue;
        std::vector<int> trial = owner;
        trial[j] = static_cast<int>(i);
        std::vector<double> trial_costs = costs;
        trial_costs[from] = part_cost(trial, from);
        trial_costs[i] = part_cost(trial, i);
        PartitionScore s = score_of(trial_costs);
        if (s.better_than(current)) {
          owner = std::move(trial);
          costs = std::move(trial_costs);
          current = std::move(s);
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  return owner;
}

TargetId select_rollout(const RolloutProblem& problem) {
  std::size_t self_index = problem.uavs.size();
  for (std::size_t i = 0; i < problem.uavs.size(); ++i) {
    if (problem.uavs[i].id == problem.self) self_index = i;
  }
  if (self_index == problem.uavs.size()) return kNoTarget;
  const std::vector<int> partition = balanced_partition(problem);
  std::vector<const RolloutTarget*> own, free;
  bool own_in_view = false;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const RolloutTarget& t = problem.targets[j];
    if (!t.eligible && partition[j] == static_cast<int>(self_index)) own_in_view = true;
    if (!t.eligible) continue;
    bool taken = false;
    for (const RolloutUav& u : problem.uavs) {
      if (u.id != problem.self && u.committed == t.id) taken = true;
    }
    if (taken) continue;
    free.push_back(&t);
    if (partition[j] == static_cast<int>(self_index)) own.push_back(&t);
  }
  // Own targets all in view: stay and keep them so. Leaving to help elsewhere (as Algorithm 3's
  // fallback does) is what opened the longest gaps on figures 9 and 11: the own part is then
  // left to nobody. A UAV with no own target at all helps with any free one.
  if (own.empty() && own_in_view) return kNoTarget;
  const std::vector<const RolloutTarget*>& candidates = own.empty() ? free : own;
  TargetId pick = kNoTarget;
  double best = std::numeric_limits<double>::infinity();
  for (const RolloutTarget* t : candidates) {
    const double cost = rollout_cost(problem, t->id, partition);
    if (cost < best || (cost == best && t->id < pick)) {
      best = cost;
      pick = t->id;
    }
  }
  return pick;
}

RolloutLimits rollout_limits(const Scenario& scenario, double vmax, double umax) {
  RolloutLimits limits;
  limits.vmax = vmax;
  limits.umax = umax;
  // Over uneven ground the footprint shrinks with the ground height (R = (Z - z) tan(alpha/2));
  // the agent knows only the highest point, so it plans for half of it, less a margin for the
  // error of the predicted position. (The smallest footprint made it plan too cautiously.)
  const double ground =
      scenario.terrain.kind == TerrainKind::procedural ? 0.5 * scenario.terrain.max_height : 0.0;
  limits.reach = std::max(0.0, footprint_radius(scenario.camera, ground) - kReachMargin);
  return limits;
}

Vec2 rollout_aim(const Scenario& scenario, const Belief& belief, std::size_t index,
                 const UavState& own, double time, double vmax, double umax) {
  return intercept(own.position, own.heading,
                   [&belief, index](double t) { return belief.predict_at(index, t); }, time,
                   rollout_limits(scenario, vmax, umax))
      .point;
}

RolloutProblem make_rollout_problem(const Scenario& scenario, const Belief& belief,
                                    const UavState& own, const std::vector<UavState>& team,
                                    const SelectionProblem& views, double time, double vmax,
                                    double umax) {
  RolloutProblem p;
  p.self = views.self;
  p.time = time;
  p.limits = rollout_limits(scenario, vmax, umax);
  for (const UavView& v : views.uavs) {
    RolloutUav u{v.id, v.position, own.heading, v.id == views.self ? kNoTarget : v.committed};
    for (const UavState& other : team) {
      if (other.uav == v.id && v.id != views.self) u.heading = other.heading;
    }
    p.uavs.push_back(u);
  }
  for (std::size_t j = 0; j < belief.size(); ++j) {
    p.targets.push_back({belief.id_at(j), belief.last_seen_at(j), views.targets[j].eligible,
                         [&belief, j](double t) { return belief.predict_at(j, t); }});
  }
  return p;
}

}  // namespace uavcov
