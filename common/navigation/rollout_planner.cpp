#include "rollout_planner.hpp"

#include "camera.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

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
// most of both footprints is used, plus a turn allowance, and the way into the own targets.
constexpr double kFootprintUse = 0.8;
constexpr double kTurnAllowance = 5.0;  // s at 1 m/s
// Teams of three or more count the way in in full. A UAV does not fly to its part ahead of time:
// while the part's targets are in a teammate's view it waits where it is, and when one leaves
// that view it flies the whole way, the target ageing all along. Counted at half (as before),
// the split of scenarios/clusters.yaml (two groups of six at opposite corners, a third UAV
// between them) gave the UAV in the middle targets of a group 60 m away, while the UAV over the
// group let them go: tau 56 s in every seed against Algorithm 3's 41.6 s. In full: team4 seeds
// 1-10, median 75.3 -> 74.9 s, and the clusters' middle UAV gets nothing it cannot reach.
constexpr double kWayInWeight = 1.0;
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
// median from 86 to 100 s: larger teams keep the split of the targets now. (The weight 1 of the
// larger teams, with two UAVs: fig9 58.7 -> 57.0 s, but its worst seed 62.8 -> 67.3 s, fig11
// 58.2 -> 57.7 s, worst 63.1 -> 66.6 s; not taken.)
constexpr double kPairWayInWeight = 0.7;
constexpr double kPairLookAhead = 10.0;  // s
// Local search passes of the partition (each pass tries every single move).
constexpr int kPartitionPasses = 20;
// The split counts a target's age (the bound in search_with) only once it has been out of view
// this long: younger ages are what the UAVs' own tours make on layouts of figure 9's size
// (tau 55-60 s), and counting them too only dealt targets back and forth between tours that
// already cover them (fig9 seeds 1-10, median tau 58.0 s without the bound, 58.7 s counting
// every age, 63.5 s from 40 s on; from 55 s and 75 s every run the same as without; wide
// 175.9, 162.2, 162.2, 165.8 and 166.9 s).
constexpr double kOldAge = 55.0;  // s

// v turned by the angle of cosine c and sine s.
Vec2 rotated(const Vec2& v, double c, double s) {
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
  // The chord of the Umax circle swept by the turn, at half the turn angle. Sine and cosine of
  // the half angle once: the sine is odd and the cosine even to the last bit, so turning by
  // side * half is these with the sine's sign flipped.
  const double half = 0.5 * angle, sine = std::sin(half), cosine = std::cos(half);
  leg.after_turn = position + 2.0 * radius * sine * rotated(travel, cosine, side * sine);
  const Vec2 rest = q - leg.after_turn;
  const double rest_norm = rest.norm();
  if (rest_norm > 0.0) leg.direction = rest / rest_norm;
  const double straight = std::max(0.0, rest_norm - limits.reach);
  leg.straight_time = straight / limits.vmax;
  leg.end = leg.after_turn + leg.direction * straight;
  return leg;
}

// A leg towards a moving target: the intercept time found by fixed-point iteration. Without
// `leg_wanted` only *point is: the leg towards the last point is not planned.
Leg plan_leg_to(const Vec2& position, const Vec2& heading,
                const std::function<Vec2(double)>& predict, double now,
                const RolloutLimits& limits, Vec2* point, bool leg_wanted = true) {
  Vec2 q = predict(now);
  Leg leg = plan_leg(position, heading, q, limits);
  double previous = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < kInterceptIterations; ++i) {
    const double arrival = now + leg.duration();
    // The same arrival as the iteration before: the same point and leg in every iteration left,
    // to the last bit, so they are not computed.
    if (arrival == previous) break;
    previous = arrival;
    q = predict(arrival);
    if (!leg_wanted && i + 1 == kInterceptIterations) break;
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

namespace {

// The flights of one choice's played-out futures. The candidates of a choice play the same team
// from the same start, so most flights recur from one candidate to the next (every teammate's
// until the self's flight changes what it finds): each flight, keyed by where, heading, when
// and to which target it starts, is planned once, and so is the list of targets it flies over.
// The same arithmetic on the same inputs: the same results to the last bit.
class FlightMemo {
 public:
  struct Flight {
    Leg leg;
    bool swept = false;  // `passes` filled
    // Targets within reach on the way, in the order they were checked: (target index, time).
    std::vector<std::pair<std::size_t, double>> passes;
  };

  Flight& flight(const Vec2& position, const Vec2& heading, double time, std::size_t target,
                 const RolloutProblem& problem) {
    const Key key{{std::bit_cast<std::uint64_t>(position.x()),
                   std::bit_cast<std::uint64_t>(position.y()),
                   std::bit_cast<std::uint64_t>(heading.x()),
                   std::bit_cast<std::uint64_t>(heading.y()), std::bit_cast<std::uint64_t>(time),
                   static_cast<std::uint64_t>(target)}};
    const auto [it, inserted] = flights_.try_emplace(key);
    if (inserted) {
      it->second.leg = plan_leg_to(position, heading, problem.targets[target].predict, time,
                                   problem.limits, nullptr);
    }
    return it->second;
  }

 private:
  using Key = std::array<std::uint64_t, 6>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 0xcbf29ce484222325ull;
      for (const std::uint64_t x : k) h = (h ^ x) * 0x100000001b3ull;
      return h;
    }
  };
  std::unordered_map<Key, Flight, KeyHash> flights_;
};

// A lower bound of the worst age of a played-out future at `now`, when every flight still to
// play starts at `now` or later: `worst` so far, and each target ages at least until `now`, as
// nothing can see it sooner (and the end, no sooner than `now`, counts its age too).
double certain_worst(const std::vector<double>& seen, double worst, double now) {
  for (const double s : seen) worst = std::max(worst, now - s);
  return worst;
}

// The rollout cost of `first`, or, once the played-out future is sure to cost more than `cutoff`,
// a value above `cutoff` without playing the rest: the worst age only grows, and the mean share
// added to it at the end is not negative, so a lower bound of the worst age above `cutoff`
// already loses to a candidate of cost `cutoff`. The same cost to the last bit whenever it is at
// most `cutoff`.
double played_cost(const RolloutProblem& problem, TargetId first, const std::vector<int>& partition,
                   FlightMemo& memo,
                   double cutoff = std::numeric_limits<double>::infinity()) {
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
  // How many UAVs still flying are bound for each target: the base policy leaves those alone.
  std::vector<int> claims(m, 0);
  for (const SimUav& u : uavs) {
    if (u.destination >= 0) ++claims[static_cast<std::size_t>(u.destination)];
  }
  const auto see = [&](std::size_t k, double t) {
    if (t <= seen[k]) return;
    worst = std::max(worst, t - seen[k]);
    seen[k] = t;
  };
  // Which targets each row chooses among: its part (those that own one choose inside it, as
  // select_rollout makes every UAV do), or all.
  std::vector<std::vector<std::size_t>> choices(uavs.size());
  for (std::size_t k = 0; k < partition.size(); ++k) {
    if (partition[k] >= 0) choices[static_cast<std::size_t>(partition[k])].push_back(k);
  }
  for (std::vector<std::size_t>& c : choices) {
    if (!c.empty()) continue;
    for (std::size_t k = 0; k < m; ++k) c.push_back(k);
  }
  std::vector<double> times;  // scratch of the sweeps below
  std::vector<Vec2> where;
  for (int events = 0; events < kMaxEvents; ++events) {
    // The UAV that is free first moves next (ties: the smaller id, as the rows are sorted).
    std::size_t next = uavs.size();
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      if (!uavs[i].done && (next == uavs.size() || uavs[i].time < uavs[next].time)) next = i;
    }
    if (next == uavs.size()) break;
    const double bound = certain_worst(seen, worst, std::min(uavs[next].time, end));
    if (bound > cutoff) return bound;
    SimUav& u = uavs[next];
    if (u.destination < 0) {
      // Base policy: the unclaimed target of the own part (any, without a part) of the largest
      // age on arrival per second of flight.
      double best = -std::numeric_limits<double>::infinity();
      for (const std::size_t k : choices[next]) {
        if (claims[k] > 0) continue;
        const double arrival =
            u.time + memo.flight(u.position, u.heading, u.time, k, problem).leg.duration();
        const double rank = (arrival - seen[k]) / (arrival - u.time + kFlightOffset);
        if (rank > best) {
          best = rank;
          u.destination = static_cast<int>(k);
        }
      }
      if (u.destination < 0) {
        u.done = true;
        continue;
      }
      ++claims[static_cast<std::size_t>(u.destination)];
    }
    const auto k = static_cast<std::size_t>(u.destination);
    FlightMemo::Flight& flight = memo.flight(u.position, u.heading, u.time, k, problem);
    const Leg leg = flight.leg;
    if (!flight.swept) {
      // Targets flown over on the way, checked every kPassStep. The UAV flies at most at Vmax
      // and a target's prediction at most at its max_speed, so a target `gap` metres beyond
      // reach stays beyond it for gap / (their sum) seconds: those checks are skipped.
      const double stop = std::min(end, u.time + leg.duration());
      times.clear();
      where.clear();
      for (double t = u.time + kPassStep; t < stop; t += kPassStep) {
        times.push_back(t);
        where.push_back(leg.at(t - u.time));
      }
      for (std::size_t j = 0; j < m; ++j) {
        if (j == k) continue;
        const double closing = (limits.vmax + problem.targets[j].max_speed) * (1.0 + 1e-6);
        for (std::size_t a = 0; a < times.size();) {
          const double gap = (problem.targets[j].predict(times[a]) - where[a]).norm() - limits.reach;
          if (gap <= 0.0) {
            flight.passes.emplace_back(j, times[a]);
            ++a;
            continue;
          }
          const double steps = std::floor(gap / (closing * kPassStep) * (1.0 - 1e-6));
          a += steps >= 1.0 ? static_cast<std::size_t>(std::min(steps, 1e9)) : 1;
        }
      }
      flight.swept = true;
    }
    for (const auto& [j, t] : flight.passes) see(j, t);
    --claims[k];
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

}  // namespace

double rollout_cost(const RolloutProblem& problem, TargetId first,
                    const std::vector<int>& partition) {
  FlightMemo memo;
  return played_cost(problem, first, partition, memo);
}

namespace {

// The shortest closed tour through a set of targets (exact up to 7, else nearest neighbour and
// 2-opt), each leg costing max(0, d - 2 r footprint_use) + kTurnAllowance. The partition search
// asks for the same sets again and again (every trial move re-scores the UAV it takes a target
// from, once per receiving UAV), so each set's tour is computed once. A tour's length is summed
// leg by leg from its first target, as it always was, and only orders that cannot win are left
// unsummed: the costs are the same to the last bit as summing every order.
class TourCosts {
 public:
  // A set of targets: their indices, ascending.
  using Members = std::vector<std::uint32_t>;

  TourCosts(const std::vector<Vec2>& points, double reach, double footprint_use)
      : m_(points.size()), legs_(m_ * m_) {
    // Each pair once: b - a is a - b negated, of the same norm to the last bit.
    for (std::size_t a = 0; a < m_; ++a) {
      for (std::size_t b = a; b < m_; ++b) {
        legs_[a * m_ + b] = legs_[b * m_ + a] =
            std::max(0.0, (points[a] - points[b]).norm() - 2.0 * reach * footprint_use) +
            kTurnAllowance;
      }
    }
  }

  // The two shortest legs from each target of a set to the others of it (infinite where there
  // are not so many), and the sum of both over the set: what lower_bound_adding() needs to bound
  // a set grown by one target.
  struct Degrees {
    std::vector<double> first, second;  // per member, in the order of the members
    double sum = 0.0;
  };
  Degrees degrees(const Members& points) const {
    Degrees d;
    d.first.assign(points.size(), std::numeric_limits<double>::infinity());
    d.second = d.first;
    for (std::size_t a = 0; a < points.size(); ++a) {
      for (std::size_t b = 0; b < points.size(); ++b) {
        if (a != b) keep_two(d.first[a], d.second[a], edge(points[a], points[b]));
      }
      d.sum += d.first[a] + d.second[a];
    }
    return d;
  }

  // A lower bound of cost(points with `added`), cheap: every target of a closed tour has two
  // legs, at least its two shortest ones (a pair's tour is its one leg twice). A member's two
  // shortest with `added` are its own two but for the second, which a shorter leg e to `added`
  // replaces: the sum falls by second - e. Below the computed cost by a margin far beyond the
  // rounding of a sum of a few hundred legs.
  double lower_bound_adding(const Members& points, const Degrees& d, std::uint32_t added) const {
    const std::size_t n = points.size() + 1;
    if (n <= 1) return 0.0;
    if (n == 2) return kBoundMargin * 2.0 * edge(points[0], added);
    // Three: the tour (each member has one other, its second is infinite).
    if (n == 3) {
      return kBoundMargin *
             (edge(points[0], points[1]) + edge(points[1], added) + edge(added, points[0]));
    }
    double fall = 0.0;
    double first = std::numeric_limits<double>::infinity(), second = first;
    for (std::size_t a = 0; a < points.size(); ++a) {
      const double e = edge(points[a], added);
      keep_two(first, second, e);
      fall += std::max(0.0, d.second[a] - e);
    }
    return kBoundMargin * 0.5 * ((d.sum - fall) + first + second);
  }

  // A lower bound of cost(points with `added`) from `floor`, a lower bound of the shortest tour
  // of `points` (at least two of them): the shortest tour through them and `added` enters and
  // leaves `added` from two of them, a and b, and without it, going from a to b directly, is a
  // tour of `points`, no shorter than theirs. So it is at least `floor` plus the least
  // e(a, added) + e(added, b) - e(a, b) over the pairs (the legs need not obey the triangle
  // inequality: that term can be negative). Usually far closer than lower_bound_adding(), as it
  // starts from the set's exact tour. Less a margin far beyond the rounding of these sums.
  double lower_bound_inserting(const Members& points, double floor, std::uint32_t added) const {
    if (points.size() < 2) return -std::numeric_limits<double>::infinity();
    double largest = 0.0;
    const double least = least_insertion(points, added, points.size(), largest);
    return floor + least - kInsertionMargin * (floor + 3.0 * largest);
  }

  // A lower bound of the shortest tour of `points`, whose Degrees are `d`: their cost when it is
  // exact (kExactPoints or fewer); else the exact tour of kExactPoints of them plus, for each of
  // the others put back one by one, the least it can add (as lower_bound_inserting). The one put
  // back last is the one farthest from its nearest neighbour, which adds the most.
  double shortest_at_least(const Members& points, const Degrees& d) {
    if (points.size() <= kExactPoints) return cost(points);
    Members rest = points;
    std::vector<double> nearest = d.first;
    double added = 0.0, largest = 0.0;
    while (rest.size() > kExactPoints) {
      const auto pick = static_cast<std::size_t>(
          std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
      added += least_insertion(rest, rest[pick], pick, largest);
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(pick));
      nearest.erase(nearest.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    const double base = cost(rest);
    const double steps = static_cast<double>(points.size() - rest.size());
    return base + added - kInsertionMargin * (base + 3.0 * largest * steps);
  }

  double cost(const Members& points) {
    if (m_ <= 64) {
      // A set of at most 64 targets is keyed by its bits: no key to allocate and hash.
      std::uint64_t bits = 0;
      for (const std::uint32_t j : points) bits |= std::uint64_t{1} << j;
      const auto [it, inserted] = small_memo_.try_emplace(bits, 0.0);
      if (inserted) it->second = tour(points);
      return it->second;
    }
    const auto found = memo_.find(points);
    if (found != memo_.end()) return found->second;
    const double c = tour(points);
    memo_.emplace(points, c);
    return c;
  }

 private:
  static constexpr double kBoundMargin = 1.0 - 1e-12;
  // Sets of up to this many targets get the exact tour.
  static constexpr std::size_t kExactPoints = 7;
  // Far above the rounding error of a sum of a few hundred legs, relative to its size.
  static constexpr double kRoundingBound = 1e-7;
  // The margin of the insertion bounds, relative to the sizes summed: far above their rounding.
  static constexpr double kInsertionMargin = 1e-9;

  struct MembersHash {
    std::size_t operator()(const Members& w) const {
      std::size_t h = 0xcbf29ce484222325ull;
      for (const std::uint32_t x : w) h = (h ^ x) * 0x100000001b3ull;
      return h;
    }
  };

  double edge(std::size_t a, std::size_t b) const { return legs_[a * m_ + b]; }

  // The least e(a, added) + e(added, b) - e(a, b) over the pairs a != b of `points` other than
  // the one at index `skip`; `largest` grows to the largest leg looked at.
  double least_insertion(const Members& points, std::uint32_t added, std::size_t skip,
                         double& largest) const {
    const std::size_t n = points.size();
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < n; ++a) {
      if (a == skip) continue;
      const double ea = edge(points[a], added);
      largest = std::max(largest, ea);
      for (std::size_t b = a + 1; b < n; ++b) {
        if (b == skip) continue;
        const double ab = edge(points[a], points[b]);
        least = std::min(least, ea + edge(added, points[b]) - ab);
        largest = std::max(largest, ab);
      }
    }
    return least;
  }

  static void keep_two(double& first, double& second, double e) {
    if (e < first) {
      second = first;
      first = e;
    } else if (e < second) {
      second = e;
    }
  }

  // The nearest-neighbour tour from the first point: ties to the earlier point.
  std::vector<std::size_t> nearest_neighbour_tour(const Members& points) const {
    const std::size_t n = points.size();
    std::vector<std::size_t> t{0};
    std::vector<bool> used(n, false);
    used[0] = true;
    while (t.size() < n) {
      std::size_t best = n;
      for (std::size_t j = 0; j < n; ++j) {
        if (!used[j] &&
            (best == n || edge(points[t.back()], points[j]) < edge(points[t.back()], points[best])))
          best = j;
      }
      used[best] = true;
      t.push_back(best);
    }
    return t;
  }

  double tour(const Members& points) {
    const std::size_t n = points.size();
    if (n <= 1) return 0.0;
    if (n <= kExactPoints) return exact_tour(points);
    // Nearest neighbour, then 2-opt: reverse t[i..k] while that shortens the tour by more than
    // 1e-9. A trial tour's first i - 1 legs are the tour's, so its sum starts from theirs.
    std::vector<std::size_t> t = nearest_neighbour_tour(points);
    std::vector<double> prefix(n + 1, 0.0);  // prefix[r]: the sum of the tour's first r legs
    const auto refresh = [&] {
      for (std::size_t r = 1; r <= n; ++r) {
        prefix[r] = prefix[r - 1] + edge(points[t[r - 1]], points[t[r % n]]);
      }
    };
    refresh();
    double current = prefix[n];
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t i = 1; i + 1 < n; ++i) {
        for (std::size_t k = i + 1; k < n; ++k) {
          const auto at = [&](std::size_t r) {
            r %= n;
            return points[t[r < i || r > k ? r : i + k - r]];
          };
          // The change of length in exact arithmetic (legs are symmetric, so the reversed stretch
          // adds up to the same): a reversal that lengthens the tour by more than the rounding of
          // its sum can ever amount to is not summed.
          const std::size_t before = points[t[i - 1]], first = points[t[i]],
                            last = points[t[k]], after = points[t[(k + 1) % n]];
          const double change = edge(before, last) + edge(first, after) - edge(before, first) -
                                edge(last, after);
          if (change > kRoundingBound * (1.0 + current)) continue;
          double l = prefix[i - 1];
          for (std::size_t r = i - 1; r < n && l + 1e-9 < current; ++r) l += edge(at(r), at(r + 1));
          if (l + 1e-9 < current) {
            std::reverse(t.begin() + static_cast<std::ptrdiff_t>(i),
                         t.begin() + static_cast<std::ptrdiff_t>(k) + 1);
            refresh();
            current = l;
            improved = true;
          }
        }
      }
    }
    return current;
  }

  // The shortest over every order that starts at the first point, by dynamic programming over
  // the sets of points visited (Held and Karp): shortest[set][last] is the least sum, leg by
  // leg from the first point, of a path through `set` ending at `last`, the least over the paths
  // through `set` less `last` extended by their leg to it. Rounding is monotone, so the least of
  // the extended sums is the extension of the least: the same minimum, to the last bit, as
  // summing every order (and a minimum does not depend on the order it is taken in). Only the
  // points of each set are visited, in local arrays.
  double exact_tour(const Members& points) const {
    static_assert(kExactPoints == 7, "one case per size below");
    switch (points.size()) {
      case 2: return held_karp<1>(points);
      case 3: return held_karp<2>(points);
      case 4: return held_karp<3>(points);
      case 5: return held_karp<4>(points);
      case 6: return held_karp<5>(points);
      default: return held_karp<6>(points);
    }
  }

  // exact_tour of `kFree` + 1 points: of a fixed size, so that each row below is a loop of a
  // fixed width, vectorised.
  template <std::size_t kFree>
  double held_karp(const Members& points) const {
    constexpr std::size_t full = (std::size_t{1} << kFree) - 1;
    // Point a + 1 is bit a of a set. leg[before][last]: the leg between them.
    std::array<double, kFree * kFree> leg;
    std::array<double, kFree> out, back;  // from the first point, and back to it
    for (std::size_t a = 0; a < kFree; ++a) {
      out[a] = edge(points[0], points[a + 1]);
      back[a] = edge(points[a + 1], points[0]);
      for (std::size_t b = 0; b < kFree; ++b) leg[a * kFree + b] = edge(points[a + 1], points[b + 1]);
    }
    // shortest[rest][last], `last` not in `rest`: the least over the paths through `rest` ending
    // at `last`. Each row is taken over every `last` at once, also those in `rest` (never read).
    std::array<double, (full + 1) * kFree> shortest;
    for (std::size_t last = 0; last < kFree; ++last) shortest[last] = 0.0 + out[last];
    for (std::size_t rest = 1; rest < full; ++rest) {
      double* row = &shortest[rest * kFree];
      std::fill(row, row + kFree, std::numeric_limits<double>::infinity());
      for (std::size_t r = rest; r != 0; r &= r - 1) {
        const auto before = static_cast<std::size_t>(std::countr_zero(r));
        const double to = shortest[(rest ^ (std::size_t{1} << before)) * kFree + before];
        const double* from = &leg[before * kFree];
        for (std::size_t last = 0; last < kFree; ++last) {
          row[last] = std::min(row[last], to + from[last]);
        }
      }
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t last = 0; last < kFree; ++last) {
      best = std::min(best, shortest[(full ^ (std::size_t{1} << last)) * kFree + last] + back[last]);
    }
    return best;
  }

  std::size_t m_;
  std::vector<double> legs_;
  std::unordered_map<Members, double, MembersHash> memo_;
  std::unordered_map<std::uint64_t, double> small_memo_;
};

// The per-UAV costs of a partition, largest first, compared lexicographically (the largest,
// then the next largest, ...) with a tolerance so that rounding cannot make two UAVs disagree.
// Comparing only the largest and the total stalls with three or more UAVs: a move that relieves
// the second busiest UAV changes neither.
struct PartitionScore {
  std::vector<double> costs;  // sorted, largest first
  bool better_than(const PartitionScore& o, double tolerance) const {
    for (std::size_t i = 0; i < costs.size(); ++i) {
      if (costs[i] + tolerance < o.costs[i]) return true;
      if (costs[i] > o.costs[i] + tolerance) return false;
    }
    return false;
  }
};

}  // namespace

std::vector<int> balanced_partition(const RolloutProblem& problem) {
  return search_partition(problem, {}, kPartitionTolerance).owner;
}

namespace {

// What every search of one problem's partition shares: the targets' positions the split is made
// at, the UAVs' ways into them, and the tours of the sets tried (the searches from different
// starts try many of the same sets).
struct PartitionInputs {
  std::vector<Vec2> q;
  double way_in_weight = 0.0;
  TourCosts tours;
  std::vector<double> way_in;  // row i: how far UAV i is from each target's footprint
  std::vector<double> age;     // per target, m: its age now at Vmax, 0 unless older than kOldAge
  bool bounds = true;          // rule moves out by the lower bounds of their receiving cost

  explicit PartitionInputs(const RolloutProblem& problem)
      : q(positions(problem)),
        way_in_weight(problem.uavs.size() == 2 ? kPairWayInWeight : kWayInWeight),
        tours(q, problem.limits.reach,
              problem.uavs.size() == 2 ? kFootprintUse : kTeamFootprintUse),
        way_in(problem.uavs.size() * q.size()) {
    const std::size_t m = q.size();
    age.reserve(m);
    for (const RolloutTarget& t : problem.targets) {
      const double since = problem.time - t.last_seen;
      age.push_back(t.eligible && since > kOldAge ? since * problem.limits.vmax : 0.0);
    }
    for (std::size_t i = 0; i < problem.uavs.size(); ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        way_in[i * m + j] =
            std::max(0.0, (q[j] - problem.uavs[i].position).norm() - problem.limits.reach);
      }
    }
  }

  static std::vector<Vec2> positions(const RolloutProblem& problem) {
    const double at = problem.time + (problem.uavs.size() == 2 ? kPairLookAhead : 0.0);
    std::vector<Vec2> q;
    q.reserve(problem.targets.size());
    for (const RolloutTarget& t : problem.targets) q.push_back(t.predict(at));
    return q;
  }
};

ScoredPartition search_with(const RolloutProblem& problem, const std::vector<int>& start,
                            double tolerance, PartitionInputs& inputs) {
  const std::size_t n = problem.uavs.size(), m = problem.targets.size();
  const std::vector<Vec2>& q = inputs.q;
  const double way_in_weight = inputs.way_in_weight;
  ScoredPartition out;
  out.owner.assign(m, n == 0 ? -1 : 0);
  if (n == 0) return out;
  std::vector<int>& owner = out.owner;
  const bool from_start =
      start.size() == m && std::all_of(start.begin(), start.end(), [&](int row) {
        return row >= 0 && static_cast<std::size_t>(row) < n;
      });
  if (from_start) {
    owner = start;
  } else {
    // The Voronoi cells (20) of Algorithm 3: nearest UAV, ties to the first row.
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
  }
  // One UAV's cost for a set of targets; a move changes only the two UAVs it involves, so only
  // those are re-scored, and each set's tour is computed once (TourCosts).
  TourCosts& tours = inputs.tours;
  const std::vector<double>& way_in = inputs.way_in;
  std::vector<TourCosts::Members> members(n);
  for (std::size_t j = 0; j < m; ++j) {
    members[static_cast<std::size_t>(owner[j])].push_back(static_cast<std::uint32_t>(j));
  }
  const auto nearest = [&](const TourCosts::Members& set, std::size_t i) {
    double d = std::numeric_limits<double>::infinity();
    for (const std::uint32_t j : set) d = std::min(d, way_in[i * m + j]);
    return d;
  };
  // A part's cost is at least the age each of its old targets (kOldAge) will have when the owner
  // first gets to it: its age now plus the direct flight there (the tour and way in count every
  // target as if just seen). Without it the split of scenarios/wide.yaml (two UAVs, five targets
  // on a 200 m square) left two targets near UAV 1's start in UAV 2's part, unseen for 170 s,
  // while UAV 1 flew 85 m to a lone target and circled it: wide seeds 1-10, median tau
  // 175.9 -> 165.8 s; figures 9 and 11, team4, clusters and crossing every run the same; team8
  // the same median (docs/results.md, "Why `wide` loses").
  const std::vector<double>& age = inputs.age;
  const auto part_cost = [&](const TourCosts::Members& set, std::size_t i) {
    if (set.empty()) return 0.0;
    double cost = tours.cost(set) + way_in_weight * nearest(set, i);
    for (const std::uint32_t j : set) {
      if (age[j] > 0.0) cost = std::max(cost, age[j] + way_in[i * m + j]);
    }
    return cost;
  };
  const auto score_of = [](std::vector<double> costs) {
    std::sort(costs.begin(), costs.end(), std::greater<>());
    return PartitionScore{std::move(costs)};
  };
  // Whether a move that turns the costs {a, b} of two UAVs into {a', y} can be better (by
  // PartitionScore) than before, knowing y >= receiving. Not when y exceeds max(a, b) by more
  // than the comparison's tolerance n times over: every UAV costlier than max(a, b) stays so
  // and the receiver joins them, so the sorted costs do not fall anywhere down to the rank of
  // max(a, b), and they grow by y - max(a, b) in sum up to there, more than a tolerance at
  // some rank. The bound alone leaves most moves untried, their tours uncomputed.
  const double slack = 2.0 * tolerance * static_cast<double>(n);
  const auto may_improve = [&](double receiving, double a, double b) {
    return receiving <= std::max(a, b) + slack;
  };
  std::vector<double> costs(n);
  std::vector<TourCosts::Degrees> degrees(n);
  std::vector<double> way_in_of(n);  // nearest(members[i], i)
  // tours.shortest_at_least(members[i]), computed when first needed (NaN until then).
  std::vector<double> floor_of(n);
  const auto refresh = [&](std::size_t i) {
    costs[i] = part_cost(members[i], i);
    degrees[i] = tours.degrees(members[i]);
    way_in_of[i] = nearest(members[i], i);
    floor_of[i] = std::numeric_limits<double>::quiet_NaN();
  };
  for (std::size_t i = 0; i < n; ++i) refresh(i);
  PartitionScore current = score_of(costs);
  TourCosts::Members without, with;
  std::vector<double> trial_costs;
  for (int pass = 0; pass < kPartitionPasses; ++pass) {
    bool improved = false;
    for (std::size_t j = 0; j < m; ++j) {
      const auto target = static_cast<std::uint32_t>(j);
      for (std::size_t i = 0; i < n; ++i) {
        const auto from = static_cast<std::size_t>(owner[j]);
        if (from == i) continue;
        // A move that leaves the receiving UAV costlier than both UAVs were is no better,
        // whatever it does to the giving one: ruled out by a bound, without the tour. Two
        // bounds, the cheap one first; the second rules out four in five of the moves the first
        // leaves (team4), whose tours were computed only to be thrown away.
        if (inputs.bounds) {
          const double way = way_in_weight * std::min(way_in_of[i], way_in[i * m + j]);
          const double adding = tours.lower_bound_adding(members[i], degrees[i], target);
          if (!may_improve(adding + way, costs[from], costs[i])) continue;
          if (members[i].size() >= 2) {
            if (std::isnan(floor_of[i])) {
              floor_of[i] = tours.shortest_at_least(members[i], degrees[i]);
            }
            const double inserting = tours.lower_bound_inserting(members[i], floor_of[i], target);
            if (!may_improve(inserting + way, costs[from], costs[i])) continue;
          }
        }
        with = members[i];
        with.insert(std::lower_bound(with.begin(), with.end(), target), target);
        const double receiving = part_cost(with, i);
        if (!may_improve(receiving, costs[from], costs[i])) continue;
        without = members[from];
        without.erase(std::lower_bound(without.begin(), without.end(), target));
        trial_costs = costs;
        trial_costs[from] = part_cost(without, from);
        trial_costs[i] = receiving;
        PartitionScore s = score_of(trial_costs);
        if (s.better_than(current, tolerance)) {
          owner[j] = static_cast<int>(i);
          std::swap(members[from], without);
          std::swap(members[i], with);
          refresh(from);
          refresh(i);
          current = std::move(s);
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  out.costs = std::move(current.costs);
  return out;
}

}  // namespace

ScoredPartition search_partition(const RolloutProblem& problem, const std::vector<int>& start,
                                 double tolerance, bool bounds) {
  PartitionInputs inputs(problem);
  inputs.bounds = bounds;
  return search_with(problem, start, tolerance, inputs);
}

std::vector<ScoredPartition> search_partitions(const RolloutProblem& problem,
                                               const std::vector<std::vector<int>>& starts,
                                               double tolerance) {
  PartitionInputs inputs(problem);
  std::vector<ScoredPartition> out;
  out.reserve(starts.size());
  for (const std::vector<int>& start : starts) {
    out.push_back(search_with(problem, start, tolerance, inputs));
  }
  return out;
}

bool better_partition(const ScoredPartition& a, const ScoredPartition& b, double margin) {
  return PartitionScore{a.costs}.better_than(PartitionScore{b.costs}, margin);
}

TargetId select_rollout(const RolloutProblem& problem) {
  return select_rollout(problem, balanced_partition(problem));
}

TargetId select_rollout(const RolloutProblem& problem, const std::vector<int>& given) {
  const std::vector<int> partition =
      given.size() == problem.targets.size() ? given : std::vector<int>(problem.targets.size(), -1);
  std::size_t self_index = problem.uavs.size();
  for (std::size_t i = 0; i < problem.uavs.size(); ++i) {
    if (problem.uavs[i].id == problem.self) self_index = i;
  }
  if (self_index == problem.uavs.size()) return kNoTarget;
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
  FlightMemo flights;
  for (const RolloutTarget* t : candidates) {
    const double cost = played_cost(problem, t->id, partition, flights, best);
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
  // intercept(...).point, without planning the leg to it (its time is not needed here).
  Vec2 point = Vec2::Zero();
  plan_leg_to(own.position, own.heading,
              [&belief, index](double t) { return belief.predict_at(index, t); }, time,
              rollout_limits(scenario, vmax, umax), &point, false);
  return point;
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
                         [&belief, j](double t) { return belief.predict_at(j, t); },
                         belief.speed_bound_at(j)});
  }
  return p;
}

}  // namespace uavcov
