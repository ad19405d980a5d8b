#include "link_model.hpp"

#include "counter_rng.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov {

namespace {
// One stream per kind of draw, so that no two decisions share a number.
constexpr std::uint64_t kLossStream = 0x4C4F5353ULL;     // "LOSS"
constexpr std::uint64_t kChainStream = 0x474543ULL;      // "GEC": the chain's steps
constexpr std::uint64_t kBurstStream = 0x47454CULL;      // "GEL": loss inside a state
constexpr std::uint64_t kShadowStream = 0x534841ULL;     // "SHA"
constexpr std::uint64_t kJitterStream = 0x4A4954ULL;     // "JIT"

std::uint64_t id_bits(UavId id) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(id)); }
std::uint64_t tick_bits(Tick t) { return static_cast<std::uint64_t>(t); }
}  // namespace

double standard_normal_from(std::uint64_t bits) {
  const double u1 = 1.0 - unit_uniform(bits);  // (0, 1]
  const double u2 = unit_uniform(splitmix64(bits));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

LinkModel::LinkModel(const CommSpec& spec, std::uint64_t mission_seed)
    : spec_(spec), seed_(mission_seed) {
  const BurstSpec& b = spec_.burst;
  if (b.mean_length > 0.0 && b.bad_fraction > 0.0) {
    // A bad spell ends with probability r each tick, so it lasts 1 / r on average; the
    // stationary bad fraction of a two-state chain is p / (p + r).
    p_bad_good_ = 1.0 / b.mean_length;
    p_good_bad_ = std::min(1.0, b.bad_fraction * p_bad_good_ / (1.0 - b.bad_fraction));
  }
}

bool LinkModel::initial_bad(UavId from, UavId to) const {
  if (p_good_bad_ <= 0.0) return false;
  const double u = unit_uniform(hash_counter(seed_, {kChainStream, id_bits(from), id_bits(to), 0}));
  return u < spec_.burst.bad_fraction;
}

bool LinkModel::step_chain(UavId from, UavId to, Tick tick, bool was_bad) const {
  if (p_good_bad_ <= 0.0) return false;
  const double u =
      unit_uniform(hash_counter(seed_, {kChainStream, id_bits(from), id_bits(to), tick_bits(tick)}));
  return was_bad ? u >= p_bad_good_ : u < p_good_bad_;
}

bool LinkModel::bad_at(UavId from, UavId to, Tick tick) const {
  bool bad = initial_bad(from, to);
  for (Tick t = 1; t <= tick; ++t) bad = step_chain(from, to, t, bad);
  return bad;
}

double LinkModel::received_power_dbm(double distance) const {
  const RangeSpec& r = spec_.range;
  // Inside the 1 m reference distance the loss is the reference loss.
  const double d = std::max(distance, 1.0);
  return r.tx_power_dbm - (r.reference_loss_db + 10.0 * r.exponent * std::log10(d));
}

bool LinkModel::in_range(UavId from, UavId to, Tick tick, LinkTraffic what, double distance) const {
  const RangeSpec& r = spec_.range;
  switch (r.kind) {
    case RangeKind::none:
      return true;
    case RangeKind::disk:
      return distance <= r.radius;
    case RangeKind::log_distance: {
      double shadow = 0.0;
      if (r.shadowing_db > 0.0) {
        shadow = r.shadowing_db *
                 standard_normal_from(hash_counter(seed_, {kShadowStream, id_bits(from), id_bits(to),
                                                           tick_bits(tick),
                                                           static_cast<std::uint64_t>(what)}));
      }
      return received_power_dbm(distance) - shadow >= r.threshold_dbm;
    }
  }
  return true;
}

bool LinkModel::survives_loss(UavId from, UavId to, Tick tick, LinkTraffic what, bool bad) const {
  const auto what_bits = static_cast<std::uint64_t>(what);
  if (spec_.loss > 0.0) {
    const double u = unit_uniform(
        hash_counter(seed_, {kLossStream, id_bits(from), id_bits(to), tick_bits(tick), what_bits}));
    if (u < spec_.loss) return false;
  }
  if (p_good_bad_ > 0.0) {
    const double p = bad ? spec_.burst.loss_bad : spec_.burst.loss_good;
    if (p > 0.0) {
      const double u = unit_uniform(hash_counter(
          seed_, {kBurstStream, id_bits(from), id_bits(to), tick_bits(tick), what_bits}));
      if (u < p) return false;
    }
  }
  return true;
}

Tick LinkModel::latency(UavId from, UavId to, Tick tick, LinkTraffic what) const {
  const LatencySpec& l = spec_.latency;
  Tick held = l.fixed_ticks;
  if (l.jitter_ticks > 0) {
    const double u = unit_uniform(hash_counter(seed_, {kJitterStream, id_bits(from), id_bits(to),
                                                       tick_bits(tick),
                                                       static_cast<std::uint64_t>(what)}));
    held += std::min<Tick>(l.jitter_ticks,
                           static_cast<Tick>(u * static_cast<double>(l.jitter_ticks + 1)));
  }
  return held;
}

bool LinkChannel::bad_at(Tick tick) {
  if (model_->p_good_to_bad() <= 0.0) return false;  // no bursts: always good
  if (tick < chain_tick_ || chain_tick_ < 0) {
    chain_tick_ = 0;
    bad_ = model_->initial_bad(from_, to_);
  }
  for (; chain_tick_ < tick; ++chain_tick_) bad_ = model_->step_chain(from_, to_, chain_tick_ + 1, bad_);
  return bad_;
}

std::optional<Tick> LinkChannel::deliver(Tick tick, LinkTraffic what, double distance) {
  const Tick at = std::max<Tick>(tick, 0);
  const bool bad = bad_at(at);
  if (!model_->in_range(from_, to_, at, what, distance)) return std::nullopt;
  if (!model_->survives_loss(from_, to_, at, what, bad)) return std::nullopt;
  return at + model_->latency(from_, to_, at, what);
}

}  // namespace uavcov
