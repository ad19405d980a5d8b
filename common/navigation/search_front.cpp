#include "search_front.hpp"

#include "counter_rng.hpp"
#include "nearest.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov {

ReachableSet::ReachableSet(const RegionSpec& region, double cell)
    : cell_(cell),
      columns_(std::max(1, static_cast<int>(std::ceil(region.width / cell)))),
      rows_(std::max(1, static_cast<int>(std::ceil(region.height / cell)))),
      cells_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0),
      scratch_(cells_.size(), 0),
      seen_(cells_.size(), 0) {}

void ReachableSet::reset(const Vec2& at_point, double time, double speed) {
  if (count_ > 0) {
    for (int r = min_row_; r <= max_row_; ++r)
      std::fill_n(cells_.begin() + r * columns_ + min_column_, max_column_ - min_column_ + 1, 0);
  }
  if (any_seen_) std::fill(seen_.begin(), seen_.end(), 0);
  any_seen_ = false;
  const int c = std::clamp(static_cast<int>(std::floor(at_point.x() / cell_)), 0, columns_ - 1);
  const int r = std::clamp(static_cast<int>(std::floor(at_point.y() / cell_)), 0, rows_ - 1);
  at(c, r) = kUnseen;
  count_ = 1;
  min_column_ = max_column_ = c;
  min_row_ = max_row_ = r;
  origin_ = at_point;
  since_ = time;
  speed_ = std::max(0.0, speed);
  steps_ = 0;
}

double ReachableSet::front_radius(double time) const {
  return speed_ * std::max(0.0, time - since_);
}

void ReachableSet::grow_to(double time) {
  // The target is within r of p, so its cell's centre within r + sqrt 2 cells of p's cell's.
  const int due = static_cast<int>(std::ceil(front_radius(time) / cell_ + 1.5));
  if (due <= steps_) return;
  // Alternating 8- and 4-neighbour steps grow about one cell per step in every direction.
  while (steps_ < due && count_ > 0) {
    dilate(steps_ % 2 == 0);
    ++steps_;
  }
  steps_ = due;
  cut_to_disc(front_radius(time));
}

void ReachableSet::dilate(bool diagonal) {
  const int c0 = std::max(0, min_column_ - 1), c1 = std::min(columns_ - 1, max_column_ + 1);
  const int r0 = std::max(0, min_row_ - 1), r1 = std::min(rows_ - 1, max_row_ + 1);
  for (int r = r0; r <= r1; ++r)
    std::copy_n(cells_.begin() + r * columns_ + c0, c1 - c0 + 1, scratch_.begin() + r * columns_ + c0);
  const auto old = [&](int c, int r) -> std::uint8_t {
    return c >= 0 && c < columns_ && r >= 0 && r < rows_
               ? scratch_[static_cast<std::size_t>(r * columns_ + c)]
               : std::uint8_t{0};
  };
  count_ = 0;
  int nc0 = columns_, nc1 = -1, nr0 = rows_, nr1 = -1;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      std::uint8_t v = std::max({old(c, r), old(c - 1, r), old(c + 1, r), old(c, r - 1), old(c, r + 1)});
      if (diagonal)
        v = std::max({v, old(c - 1, r - 1), old(c + 1, r - 1), old(c - 1, r + 1), old(c + 1, r + 1)});
      // A cell seen since the sighting can only have been refilled from its edge.
      if (v > kRefilled && seen_[static_cast<std::size_t>(r * columns_ + c)] != 0) v = kRefilled;
      at(c, r) = v;
      if (v == 0) continue;
      ++count_;
      nc0 = std::min(nc0, c), nc1 = std::max(nc1, c), nr0 = std::min(nr0, r), nr1 = std::max(nr1, r);
    }
  }
  min_column_ = nc0, max_column_ = nc1, min_row_ = nr0, max_row_ = nr1;
}

void ReachableSet::cut_to_disc(double radius) {
  if (count_ == 0) return;
  // 3/4 cell: a cell whose centre is outside the disc can still hold points inside it.
  const double limit = radius + 0.75 * cell_;
  for (int r = min_row_; r <= max_row_; ++r) {
    for (int c = min_column_; c <= max_column_; ++c) {
      std::uint8_t& v = at(c, r);
      if (v != 0 && (centre_of(c, r) - origin_).norm() > limit) {
        v = 0;
        --count_;
      }
    }
  }
}

void ReachableSet::clear(const Vec2& centre, double radius) {
  if (count_ == 0) return;
  const int c0 = std::max(min_column_, static_cast<int>(std::floor((centre.x() - radius) / cell_)));
  const int c1 = std::min(max_column_, static_cast<int>(std::floor((centre.x() + radius) / cell_)));
  const int r0 = std::max(min_row_, static_cast<int>(std::floor((centre.y() - radius) / cell_)));
  const int r1 = std::min(max_row_, static_cast<int>(std::floor((centre.y() + radius) / cell_)));
  const double inner = radius - cell_ / std::sqrt(2.0);
  if (inner <= 0.0) return;
  const double r2 = inner * inner;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      std::uint8_t& v = at(c, r);
      if (v == 0 || (centre_of(c, r) - centre).squaredNorm() > r2) continue;
      v = 0;
      --count_;
      // Seen while the target could be there: what comes back is refilled from the edge.
      seen_[static_cast<std::size_t>(r * columns_ + c)] = 1;
      any_seen_ = true;
    }
  }
}

void ReachableSet::refill(double time, double speed) {
  speed_ = std::max(speed_, speed);
  const double limit = front_radius(time) + 0.75 * cell_;
  std::fill(cells_.begin(), cells_.end(), 0);
  count_ = 0;
  min_column_ = columns_, max_column_ = -1, min_row_ = rows_, max_row_ = -1;
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < columns_; ++c) {
      if ((centre_of(c, r) - origin_).norm() > limit) continue;
      at(c, r) = seen_[static_cast<std::size_t>(r * columns_ + c)] != 0 ? kRefilled : kUnseen;
      ++count_;
      min_column_ = std::min(min_column_, c), max_column_ = std::max(max_column_, c);
      min_row_ = std::min(min_row_, r), max_row_ = std::max(max_row_, r);
    }
  }
  if (count_ == 0) {
    // The origin's own cell at least (a disc smaller than a cell about a point off-centre).
    reset(origin_, since_, speed_);
  }
  steps_ = static_cast<int>(std::ceil(front_radius(time) / cell_ + 1.5));
}

bool ReachableSet::contains(const Vec2& point) const {
  const int c = static_cast<int>(std::floor(point.x() / cell_));
  const int r = static_cast<int>(std::floor(point.y() / cell_));
  return c >= 0 && c < columns_ && r >= 0 && r < rows_ && possible(c, r);
}

double reachable_cell(double footprint_radius, const RegionSpec& region) {
  return std::max(footprint_radius / 8.0, std::max(region.width, region.height) / 400.0);
}

namespace {

// Weight gathered into one block of a search share: how much, and its weighted sum of places.
struct BlockMass {
  double weight = 0.0;
  Vec2 sum = Vec2::Zero();
};

// The centroid of the block with the most weight per metre of flight from `from` (`side` added
// to the distance, so that a block under the searcher is not worth infinitely much). Row-major:
// ties stay with the lower row, then column.
std::optional<Vec2> densest_block(const std::vector<BlockMass>& blocks, const Vec2& from,
                                  double side) {
  std::optional<Vec2> goal;
  double best = 0.0;
  for (const BlockMass& m : blocks) {
    if (m.weight <= 0.0) continue;
    const Vec2 centroid = m.sum / m.weight;
    const double score = m.weight / ((centroid - from).norm() + side);
    if (score > best) {
      best = score;
      goal = centroid;
    }
  }
  return goal;
}

}  // namespace

UavId front_share(const Vec2& point, const std::vector<FrontSearcher>& party) {
  const int nearest = nearest_by_id(party, point);
  return nearest < 0 ? 0 : party[static_cast<std::size_t>(nearest)].id;
}

std::optional<Vec2> front_goal(const ReachableSet& set, UavId self,
                               const std::vector<FrontSearcher>& party, double block) {
  const auto me = std::find_if(party.begin(), party.end(),
                               [&](const FrontSearcher& m) { return m.id == self; });
  if (me == party.end() || set.empty()) return std::nullopt;
  const int per_block = std::max(1, static_cast<int>(std::lround(block / set.cell())));
  const int block_columns = (set.columns() + per_block - 1) / per_block;
  const int block_rows = (set.rows() + per_block - 1) / per_block;
  std::vector<BlockMass> blocks(static_cast<std::size_t>(block_columns) *
                           static_cast<std::size_t>(block_rows));
  for (int r = 0; r < set.rows(); ++r) {
    for (int c = 0; c < set.columns(); ++c) {
      if (!set.possible(c, r)) continue;
      const Vec2 centre = set.centre_of(c, r);
      if (party.size() > 1 && front_share(centre, party) != self) continue;
      BlockMass& m = blocks[static_cast<std::size_t>((r / per_block) * block_columns + c / per_block)];
      const double w = set.unseen(c, r) ? 1.0 : kRefilledWeight;
      m.weight += w;
      m.sum += w * centre;
    }
  }
  return densest_block(blocks, me->position, per_block * set.cell());
}

SearchParticles::SearchParticles(const RegionSpec& region, int count, Motion motion)
    : region_(region), count_(count), motion_(motion) {
  samples_.reserve(static_cast<std::size_t>(count));
}

double SearchParticles::uniform() { return unit_uniform(splitmix64(stream_++)); }

double SearchParticles::normal() {
  // Box-Muller from two counter draws (1 - u keeps the logarithm finite).
  const double u = 1.0 - uniform();
  const double v = uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * v);
}

double SearchParticles::wander_speed(double base) {
  return base * (motion_.wander_slowest + (motion_.wander_fastest - motion_.wander_slowest) * uniform());
}

void SearchParticles::reset(const Vec2& at_point, const Vec2& velocity, double speed_error,
                            double time, std::uint64_t seed) {
  origin_ = at_point;
  velocity_ = velocity;
  speed_error_ = std::max(0.0, speed_error);
  since_ = time;
  steps_ = 0;
  restarts_ = 0;
  stream_ = splitmix64(seed);
  draw(1.0);
}

void SearchParticles::draw(double speed_scale) {
  samples_.clear();
  for (int i = 0; i < count_; ++i) {
    // The measured velocity is off by up to epsilon in any direction.
    const double r = speed_error_ * std::sqrt(uniform());
    const double a = 2.0 * kPi * uniform();
    const Vec2 v = velocity_ + r * Vec2(std::cos(a), std::sin(a));
    Sample s;
    s.position = origin_;
    s.heading = v.squaredNorm() > 0.0 ? std::atan2(v.y(), v.x()) : 2.0 * kPi * uniform();
    s.base = speed_scale * v.norm();
    if (i % 2 == 0) {
      s.speed = s.base;
      s.leg_left = -1.0;
    } else {
      s.speed = wander_speed(s.base);
      s.leg_left = motion_.wander_leg * uniform();  // the walker is somewhere in its leg
    }
    samples_.push_back(s);
  }
}

void SearchParticles::move(Sample& s, double dt) {
  // The unit heading is worked out again only when the heading changed (a straight mover's
  // seldom does): the same value, without a sine and cosine per sample and step.
  bool turned = s.direction.squaredNorm() == 0.0;
  if (s.leg_left < 0.0) {
    if (uniform() < motion_.straight_turn_rate * dt) s.heading = 2.0 * kPi * uniform(), turned = true;
  } else {
    s.heading += std::sqrt(motion_.wander_diffusion * dt) * normal();
    turned = true;
    s.leg_left -= dt;
    if (s.leg_left <= 0.0) {
      s.speed = wander_speed(s.base);
      s.leg_left += motion_.wander_leg;
    }
  }
  if (turned) s.direction = Vec2(std::cos(s.heading), std::sin(s.heading));
  Vec2 p = s.position + s.speed * dt * s.direction;
  // Reflected at the region's edges, as the targets are.
  const double before = s.heading;
  if (p.x() < 0.0) p.x() = -p.x(), s.heading = kPi - s.heading;
  if (p.x() > region_.width) p.x() = 2.0 * region_.width - p.x(), s.heading = kPi - s.heading;
  if (p.y() < 0.0) p.y() = -p.y(), s.heading = -s.heading;
  if (p.y() > region_.height) p.y() = 2.0 * region_.height - p.y(), s.heading = -s.heading;
  if (s.heading != before) s.direction = Vec2(std::cos(s.heading), std::sin(s.heading));
  s.position = {std::clamp(p.x(), 0.0, region_.width), std::clamp(p.y(), 0.0, region_.height)};
}

void SearchParticles::advance_to(double time) {
  const long due = static_cast<long>(std::floor((time - since_) / motion_.step + 1e-9));
  for (; steps_ < due; ++steps_) {
    for (Sample& s : samples_) move(s, motion_.step);
  }
}

void SearchParticles::clear(const Vec2& centre, double radius) {
  const double r2 = radius * radius;
  const auto inside = [&](const Sample& s) { return (s.position - centre).squaredNorm() <= r2; };
  samples_.erase(std::remove_if(samples_.begin(), samples_.end(), inside), samples_.end());
  if (2 * count() >= count_) return;
  // Faster than every sample: from the sighting afresh, half as fast again, moved to now (a
  // few times at most: a footprint over the whole region leaves nothing whatever the speed).
  while (samples_.empty() && restarts_ < kMaxRestarts) {
    ++restarts_;
    draw(std::pow(1.5, restarts_));
    for (long k = 0; k < steps_; ++k) {
      for (Sample& s : samples_) move(s, motion_.step);
    }
    samples_.erase(std::remove_if(samples_.begin(), samples_.end(), inside), samples_.end());
  }
  if (!samples_.empty()) resample();
}

void SearchParticles::resample() {
  // Every survivor is as likely as any other: copies in turn, each turned a little apart so that
  // copies of a straight mover do not stay one sample.
  const std::vector<Sample> survivors = samples_;
  samples_.clear();
  for (int i = 0; i < count_; ++i) {
    Sample s = survivors[static_cast<std::size_t>(i) % survivors.size()];
    // Turned a little, not moved: a copy moved could land in the ground just seen.
    if (i >= static_cast<int>(survivors.size())) {
      s.heading += 0.1 * normal();
      s.direction = Vec2(std::cos(s.heading), std::sin(s.heading));
    }
    samples_.push_back(s);
  }
}

std::optional<Vec2> likely_goal(const SearchParticles& particles, const RegionSpec& region,
                                UavId self, const std::vector<FrontSearcher>& party, double block) {
  const auto me = std::find_if(party.begin(), party.end(),
                               [&](const FrontSearcher& m) { return m.id == self; });
  if (me == party.end() || particles.samples().empty() || block <= 0.0) return std::nullopt;
  const int block_columns = std::max(1, static_cast<int>(std::ceil(region.width / block)));
  const int block_rows = std::max(1, static_cast<int>(std::ceil(region.height / block)));
  std::vector<BlockMass> blocks(static_cast<std::size_t>(block_columns) *
                           static_cast<std::size_t>(block_rows));
  for (const SearchParticles::Sample& s : particles.samples()) {
    if (party.size() > 1 && front_share(s.position, party) != self) continue;
    const int c = std::clamp(static_cast<int>(std::floor(s.position.x() / block)), 0, block_columns - 1);
    const int r = std::clamp(static_cast<int>(std::floor(s.position.y() / block)), 0, block_rows - 1);
    BlockMass& m = blocks[static_cast<std::size_t>(r * block_columns + c)];
    m.weight += 1.0;
    m.sum += s.position;
  }
  return densest_block(blocks, me->position, block);
}

}  // namespace uavcov
