#pragma once
// The front search (issue 20, `estimation.search: front`). A lost target last seen at p at time
// t0, moving at most v since (the paper's section 3: about constant speed, measured within
// epsilon), is at time t somewhere in the disc of radius v (t - t0) about p, less every place a
// footprint of the team has seen empty since, each such hole refilling from its edges at v.
// ReachableSet keeps that set on a grid; the searchers sweep it where it holds most per metre of
// flight. Once the middle has been seen, what is left is the front: the rim of the disc, which
// outruns an expanding square centred on p (docs/results.md, "Unknown paths").
#include "scenario.hpp"
#include "types.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace uavcov {

// Where a target can be, on a grid of square cells over the region. A cell is possible when some
// point of it can hold the target. The set grows from its possible cells by one cell per cell / v
// seconds, kept one and a half cells ahead of the front (alternating 8- and 4-neighbour
// dilations: after k of them an octagon holding the disc of k cells), and is cut back to the cells
// whose centres lie within v (t - t0) + 3/4 cell of p. So it holds every point the target can
// have reached unseen, a little more, never less (the bound holding).
class ReachableSet {
 public:
  ReachableSet() = default;
  // @pre cell > 0, region of positive size.
  ReachableSet(const RegionSpec& region, double cell);

  // Seen at `at` at `time`, moving at most `speed` m/s since: one possible cell.
  void reset(const Vec2& at, double time, double speed);
  // Grows the set to its front at `time` (>= the sighting's; earlier does nothing).
  void grow_to(double time);
  // A footprint of radius `radius` about `centre` saw no target: the cells that lie wholly
  // inside it (centre within radius - cell / sqrt 2) are no longer possible.
  void clear(const Vec2& centre, double radius);
  // Every cell of the disc about p as if nobody had looked since t0, grown to `time` with the
  // bound raised to `speed`: for a set that ran empty (the target was faster than the bound, or
  // a footprint over high ground was smaller than the flat one it was cleared with).
  void refill(double time, double speed);

  bool contains(const Vec2& point) const;
  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  double front_radius(double time) const;
  const Vec2& origin() const { return origin_; }
  double since() const { return since_; }
  double speed() const { return speed_; }
  double cell() const { return cell_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  bool possible(int column, int row) const {
    return cells_[static_cast<std::size_t>(row * columns_ + column)] != 0;
  }
  // Possible and not seen since the sighting: reached by the front itself, not refilled from
  // the edge of a footprint.
  bool unseen(int column, int row) const {
    return cells_[static_cast<std::size_t>(row * columns_ + column)] == kUnseen;
  }
  Vec2 centre_of(int column, int row) const { return {(column + 0.5) * cell_, (row + 0.5) * cell_}; }

 private:
  static constexpr std::uint8_t kRefilled = 1;
  static constexpr std::uint8_t kUnseen = 2;

  void dilate(bool diagonal);
  void cut_to_disc(double radius);
  std::uint8_t& at(int column, int row) {
    return cells_[static_cast<std::size_t>(row * columns_ + column)];
  }

  double cell_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<std::uint8_t> cells_;
  std::vector<std::uint8_t> scratch_;
  std::vector<std::uint8_t> seen_;  // cells a footprint held since the sighting
  bool any_seen_ = false;
  Vec2 origin_ = Vec2::Zero();
  double since_ = 0.0;
  double speed_ = 0.0;
  int steps_ = 0;  // dilations done since the reset
  int count_ = 0;
  // Bounds of the possible cells (inclusive; meaningless while empty), so that the work is
  // proportional to the set, not to the region.
  int min_column_ = 0, max_column_ = -1, min_row_ = 0, max_row_ = -1;
};

// The cell size of the grid a search with this footprint keeps: an eighth of the footprint
// radius, but no more than 400 cells along the region's longer side.
double reachable_cell(double footprint_radius, const RegionSpec& region);

struct FrontSearcher {
  UavId id = 0;
  Vec2 position = Vec2::Zero();
};

// The team's split of a search: a possible point is swept by the party's member nearest to it
// (ties: the smaller id), so two searchers take opposite sides of the front. Returns that
// member's id; 0 for an empty party. Input order does not matter.
UavId front_share(const Vec2& point, const std::vector<FrontSearcher>& party);

// How much a possible cell that was seen since the sighting and refilled from the footprint's
// edge counts against one the front reached unseen: a target comes into a seen hole only if it
// turned towards it.
inline constexpr double kRefilledWeight = 0.1;

// Where searcher `self` of `party` steers: the weighted centroid of the possible cells of its
// share in the block (square of side `block`, on a grid from the region's origin) whose weight
// (1 per unseen cell, kRefilledWeight per refilled one) per metre of flight,
// weight / (distance + block), is the largest (ties: the lower block row, then column).
// Nothing when its share is empty.
std::optional<Vec2> front_goal(const ReachableSet& set, UavId self,
                               const std::vector<FrontSearcher>& party, double block);

// The likely search (issue 20, `estimation.search: likely`): where the lost target probably is,
// not only where it can be. The front weights every reachable cell alike, so it sends the
// searchers to the rim, which is right for a target that goes straight on and wrong for one that
// wanders near where it was seen. SearchParticles carries samples of the target from its last
// sighting under two motions the briefing cannot tell apart: half go straight on at the measured
// speed (within epsilon) and turn now and then to any heading (a corner, a junction); half wander,
// their heading diffusing and their speed drawn again every leg between half and twice the
// measured one. A footprint that sees no target removes the samples inside it; the rest are drawn
// again when fewer than half are left. So a wanderer keeps weight near the sighting as wanderers
// walk back into seen ground, and a straight mover's weight is on its front.
class SearchParticles {
 public:
  // How the samples move; the defaults are the ones measured in docs/results.md.
  struct Motion {
    double step = 0.5;              // s between moves
    double straight_turn_rate = 1.0 / 40.0;  // 1/s: a straight mover's turns to any heading
    double wander_diffusion = 0.05;  // rad^2/s: a wanderer's heading
    double wander_leg = 5.0;         // s between a wanderer's speed draws
    double wander_slowest = 0.5;     // wanderer speeds from this to wander_fastest times |v|
    double wander_fastest = 2.0;
  };

  SearchParticles() = default;
  // @pre count > 0, region of positive size.
  SearchParticles(const RegionSpec& region, int count, Motion motion);
  SearchParticles(const RegionSpec& region, int count) : SearchParticles(region, count, Motion{}) {}

  // Seen at `at` moving at `velocity` (measured within `speed_error`) at `time`. The draws are a
  // function of `seed` alone, so teammates with the same sighting hold the same samples.
  void reset(const Vec2& at, const Vec2& velocity, double speed_error, double time,
             std::uint64_t seed);
  // Moves the samples on to `time` (whole steps from the sighting; earlier does nothing).
  void advance_to(double time);
  // A footprint of radius `radius` about `centre` saw no target: the samples inside go; drawn
  // again from the rest when fewer than half are left, from the sighting afresh (half as fast
  // again, up to four times) when none; empty only when even those are all inside it.
  void clear(const Vec2& centre, double radius);

  struct Sample {
    Vec2 position = Vec2::Zero();
    double heading = 0.0;  // rad
    Vec2 direction = Vec2::Zero();  // (cos, sin) of heading once it has moved
    double speed = 0.0;    // m/s
    double base = 0.0;     // m/s: the measured speed it was drawn from (a wanderer's legs scale it)
    double leg_left = 0.0; // s: a wanderer's time to its next speed draw; < 0 for a straight mover
  };
  const std::vector<Sample>& samples() const { return samples_; }
  int count() const { return static_cast<int>(samples_.size()); }
  double since() const { return since_; }
  const Vec2& origin() const { return origin_; }
  // How many times every sample was gone and the set was drawn afresh since the sighting.
  int restarts() const { return restarts_; }

 private:
  double uniform();
  double normal();
  double wander_speed(double base);
  void draw(double speed_scale);
  void move(Sample& sample, double dt);
  void resample();

  static constexpr int kMaxRestarts = 4;

  RegionSpec region_{};
  int count_ = 0;
  Motion motion_{};
  std::vector<Sample> samples_;
  Vec2 origin_ = Vec2::Zero();
  Vec2 velocity_ = Vec2::Zero();
  double speed_error_ = 0.0;
  double since_ = 0.0;
  long steps_ = 0;  // moves done since the sighting
  int restarts_ = 0;
  std::uint64_t stream_ = 0;  // counter of the draws
};

// Where searcher `self` of `party` steers in the likely search: as front_goal, with the samples
// of its share (front_share) in place of the possible cells: the sample centroid of the block
// whose sample count per metre of flight, count / (distance + block), is the largest (ties: the
// lower block row, then column). Nothing when its share holds no sample.
std::optional<Vec2> likely_goal(const SearchParticles& particles, const RegionSpec& region,
                                UavId self, const std::vector<FrontSearcher>& party, double block);

}  // namespace uavcov
