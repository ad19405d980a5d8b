#include "wire_convert.hpp"

#include "limits.hpp"
#include "target_path.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace uavcov::wire {

namespace {

// Bounds on what a sample may carry: the scenario loader's own (limits.hpp), so that every
// mission `uavcov check` accepts crosses the wire, and no hostile sample can make a receiver
// allocate without limit.
using limits::kMaxCoordinate;
using limits::kMaxPathPoints;
using limits::kMaxSpeed;
using limits::kMaxTargets;
using limits::kMaxTeam;
using limits::kMaxText;
// Ticks on the wire: a mission's, with room for a receiver's window beyond its end.
constexpr std::uint64_t kMaxTick = static_cast<std::uint64_t>(limits::kMaxTicks) * 2;
// Headings in radians: the loader's degrees, with rounding.
constexpr double kMaxHeadingRad = (limits::kMaxHeadingDeg + 1.0) * kPi / 180.0;

// Collects the first reason a sample is malformed.
class Check {
 public:
  explicit Check(std::string* why) : why_(why) {}
  bool ok() const { return ok_; }
  bool fail(const std::string& reason) {
    if (ok_ && why_ != nullptr) *why_ = reason;
    ok_ = false;
    return false;
  }
  bool that(bool condition, const char* reason) { return condition || fail(reason); }
  bool finite(double v, const char* what) { return that(std::isfinite(v), what); }
  bool coordinate(double v, const char* what) {
    return that(std::isfinite(v) && std::abs(v) <= kMaxCoordinate, what);
  }
  bool positive(double v, const char* what) { return that(std::isfinite(v) && v > 0.0, what); }
  bool non_negative(double v, const char* what) { return that(std::isfinite(v) && v >= 0.0, what); }

 private:
  std::string* why_;
  bool ok_ = true;
};

wire::Vec2 to_wire(const uavcov::Vec2& v) {
  wire::Vec2 w;
  w.x(v.x());
  w.y(v.y());
  return w;
}

uavcov::Vec2 from_wire(const wire::Vec2& w) { return {w.x(), w.y()}; }

bool valid_position(Check& c, const wire::Vec2& v, const char* what) {
  return c.coordinate(v.x(), what) && c.coordinate(v.y(), what);
}

// The squared length against the squared bound, not std::hypot: a lockstep UAV checks every
// observation of the whole team's clock each tick, and glibc's hypot was 3 % of its time at
// N = 64 (docs/benchmarks.md). Only a speed within rounding of the bound can tell them apart.
bool valid_velocity(Check& c, const wire::Vec2& v, const char* what) {
  return c.that(std::isfinite(v.x()) && std::isfinite(v.y()) &&
                    v.x() * v.x() + v.y() * v.y() <= kMaxSpeed * kMaxSpeed,
                what);
}

// Ids are usually 1..n in order (every shipped scenario's targets and UAVs): try the id as the
// place first, as Belief::index_of does, then search.
bool known_target(const uavcov::Mission& m, TargetId id) {
  if (id > 0 && static_cast<std::size_t>(id) <= m.priors.size() && m.priors[id - 1].target == id) {
    return true;
  }
  // Priors are sorted by id (make_mission, from_wire).
  const auto it = std::lower_bound(m.priors.begin(), m.priors.end(), id,
                                   [](const TargetPrior& p, TargetId v) { return p.target < v; });
  return it != m.priors.end() && it->target == id;
}

bool known_uav(const uavcov::Mission& m, UavId id) {
  const std::vector<UavSpec>& uavs = m.scenario.uavs;
  if (id > 0 && static_cast<std::size_t>(id) <= uavs.size() && uavs[id - 1].id == id) return true;
  return std::any_of(uavs.begin(), uavs.end(), [id](const UavSpec& u) { return u.id == id; });
}

// The UAVs a clock had a state (or a frame) of so far, to find one named twice. The world writes
// them in ascending id, so while they ascend a repeat is one comparison away; any other order is
// searched.
class UavIds {
 public:
  explicit UavIds(std::size_t expected) { ids_.reserve(expected); }
  // False when `id` was added before.
  bool add(UavId id) {
    if (ascending_ && (ids_.empty() || ids_.back() < id)) {
      ids_.push_back(id);
      return true;
    }
    ascending_ = false;
    if (std::find(ids_.begin(), ids_.end(), id) != ids_.end()) return false;
    ids_.push_back(id);
    return true;
  }

 private:
  std::vector<UavId> ids_;
  bool ascending_ = true;
};

wire::Observation to_wire(const uavcov::Observation& o) {
  wire::Observation w;
  w.target_id(o.target);
  w.time_s(o.time);
  w.position_m(to_wire(o.position));
  w.velocity_mps(to_wire(o.velocity));
  return w;
}

std::optional<uavcov::Observation> from_wire(const wire::Observation& w, const Expectations& e,
                                             Check& c) {
  if (!c.that(e.mission == nullptr || known_target(*e.mission, w.target_id()),
              "observation of an unknown target id") ||
      !c.non_negative(w.time_s(), "observation time is not a finite non-negative number") ||
      !valid_position(c, w.position_m(), "observation position is not finite or out of range") ||
      !valid_velocity(c, w.velocity_mps(), "observation velocity is not finite or out of range")) {
    return std::nullopt;
  }
  return uavcov::Observation{w.target_id(), w.time_s(), from_wire(w.position_m()),
                             from_wire(w.velocity_mps())};
}

bool observations_from_wire(const std::vector<wire::Observation>& in, const Expectations& e,
                            Check& c, std::vector<uavcov::Observation>* out) {
  if (!c.that(in.size() <= kMaxTargets, "too many observations")) return false;
  out->reserve(in.size());
  for (const wire::Observation& w : in) {
    auto o = from_wire(w, e, c);
    if (!o) return false;
    out->push_back(*o);
  }
  return true;
}

// Counts by reason (trust.hpp's phrases, or the wire's own): few, short, and not negative.
constexpr std::size_t kMaxCounts = 64;
constexpr std::size_t kMaxCountText = 256;

std::vector<wire::Count> counts_to_wire(const std::map<std::string, std::int64_t>& counts) {
  std::vector<wire::Count> out;
  out.reserve(counts.size());
  for (const auto& [what, n] : counts) {
    wire::Count c;
    c.what(what);
    c.total(static_cast<std::uint64_t>(std::max<std::int64_t>(n, 0)));
    out.push_back(std::move(c));
  }
  return out;
}

bool counts_from_wire(const std::vector<wire::Count>& in, Check& c,
                      std::map<std::string, std::int64_t>* out) {
  if (!c.that(in.size() <= kMaxCounts, "too many counts")) return false;
  for (const wire::Count& w : in) {
    if (!c.that(!w.what().empty() && w.what().size() <= kMaxCountText, "count name empty or too long") ||
        !c.that(w.total() <= (1ULL << 62), "count out of range") ||
        !c.that(out->emplace(w.what(), static_cast<std::int64_t>(w.total())).second,
                "a count named twice"))
      return false;
  }
  return true;
}

// Enumerations travel as octets: the value's table (enum_table.hpp) says which are known.
template <typename Enum>
bool enum_from_octet(Check& c, std::uint8_t raw, Enum* out, const char* what) {
  const std::optional<Enum> value = enum_from_number<Enum>(raw);
  if (!c.that(value.has_value(), what)) return false;
  *out = *value;
  return true;
}

}  // namespace

wire::Mission to_wire(const MissionSample& sample) {
  const uavcov::Mission& mission = sample.mission;
  const Scenario& s = mission.scenario;
  wire::Mission m;
  m.mission_id(sample.mission_id);
  m.scenario_name(s.name);
  m.description(s.description);
  m.time_mode(static_cast<std::uint8_t>(sample.mode));
  m.rate(sample.rate);
  m.duration_s(s.duration);
  m.dt_s(s.dt);
  m.seed(s.seed);
  m.algorithm(static_cast<std::uint8_t>(s.algorithm));
  m.region_width_m(s.region.width);
  m.region_height_m(s.region.height);
  m.camera_altitude_m(s.camera.altitude);
  m.camera_fov_rad(s.camera.fov);
  m.vmax_mps(s.uav.vmax);
  m.umax_radps(s.uav.umax);
  m.d_safe_m(s.uav.d_safe);
  m.avoidance(static_cast<std::uint8_t>(s.uav.avoidance));
  m.beta_shape(static_cast<std::uint8_t>(s.uncertainty.shape));
  m.beta_hold_s(s.uncertainty.hold);
  m.beta_rate(s.uncertainty.rate);
  m.speed_error_mps(s.estimation.speed_error);
  m.position_error_m(s.estimation.position_error);
  m.paths_known(s.estimation.paths_known);
  m.search_mode(static_cast<std::uint8_t>(s.estimation.search));
  m.help_age_s(s.estimation.help_age);
  m.lane_spacing_m(s.coverage_path.lane_spacing);
  m.lane_margin_m(s.coverage_path.margin);
  m.trajectory_period_s(s.output.trajectory_period);
  m.terrain_kind(static_cast<std::uint8_t>(s.terrain.kind));
  m.z_safe_m(s.terrain.z_safe);
  m.terrain_max_height_m(s.terrain.max_height);
  wire::LinkModel& comm = m.comm();
  comm.enabled(s.comm.enabled);
  comm.loss(s.comm.loss);
  comm.burst_mean_length(s.comm.burst.mean_length);
  comm.burst_bad_fraction(s.comm.burst.bad_fraction);
  comm.burst_loss_good(s.comm.burst.loss_good);
  comm.burst_loss_bad(s.comm.burst.loss_bad);
  comm.range_kind(static_cast<std::uint8_t>(s.comm.range.kind));
  comm.range_radius_m(s.comm.range.radius);
  comm.tx_power_dbm(s.comm.range.tx_power_dbm);
  comm.reference_loss_db(s.comm.range.reference_loss_db);
  comm.path_loss_exponent(s.comm.range.exponent);
  comm.shadowing_db(s.comm.range.shadowing_db);
  comm.threshold_dbm(s.comm.range.threshold_dbm);
  comm.latency_fixed_ticks(s.comm.latency.fixed_ticks);
  comm.latency_jitter_ticks(s.comm.latency.jitter_ticks);
  comm.max_age_s(s.comm.max_age);
  comm.dead_reckoning(s.comm.dead_reckoning);
  comm.radio(static_cast<std::uint8_t>(s.comm.radio));
  for (const UavSpec& u : s.uavs) {
    wire::UavBrief b;
    b.id(u.id);
    b.position_m(to_wire(u.position));
    b.heading_rad(u.heading);
    m.team().push_back(b);
  }
  for (const TargetSpec& t : s.targets) {
    wire::TargetBrief b;
    b.id(t.id);
    const auto prior = std::find_if(mission.priors.begin(), mission.priors.end(),
                                    [&](const TargetPrior& p) { return p.target == t.id; });
    if (prior != mission.priors.end()) {
      b.prior_position_m(to_wire(prior->position));
      b.prior_velocity_mps(to_wire(prior->velocity));
    }
    b.nominal_speed_mps(t.speed);
    // The paper's assumption is a choice of the scenario: unknown paths do not travel at all.
    b.path_known(s.estimation.paths_known);
    if (s.estimation.paths_known) {
      wire::PathBrief p;
      p.kind(static_cast<std::uint8_t>(t.path.kind));
      for (const uavcov::Vec2& v : t.path.points) p.points_m().push_back(to_wire(v));
      p.center_m(to_wire(t.path.center));
      p.radius_m(t.path.radius);
      p.clockwise(t.path.clockwise);
      b.path(p);
      b.phase(t.phase);
    }
    b.speed_variation(t.speed_variation);
    m.targets().push_back(b);
  }
  return m;
}

std::optional<MissionSample> from_wire(const wire::Mission& m, std::string* why) {
  Check c(why);
  MissionSample sample;
  uavcov::Mission& mission = sample.mission;
  Scenario& s = mission.scenario;
  c.that(!m.mission_id().empty() && m.mission_id().size() <= kMaxText, "mission id empty or too long");
  c.that(m.scenario_name().size() <= kMaxText && m.description().size() <= kMaxText,
         "mission text too long");
  enum_from_octet(c, m.time_mode(), &sample.mode, "time mode out of range");
  c.positive(m.rate(), "rate is not positive");
  c.positive(m.duration_s(), "duration is not positive");
  c.positive(m.dt_s(), "dt is not positive");
  c.that(c.ok() && m.duration_s() / m.dt_s() <= static_cast<double>(limits::kMaxTicks),
         "too many ticks");
  enum_from_octet(c, m.algorithm(), &s.algorithm, "algorithm out of range");
  c.that(std::isfinite(m.region_width_m()) && m.region_width_m() > 0.0 &&
             m.region_width_m() <= limits::kMaxRegion && std::isfinite(m.region_height_m()) &&
             m.region_height_m() > 0.0 && m.region_height_m() <= limits::kMaxRegion,
         "region size not in (0, kMaxRegion]");
  c.that(std::isfinite(m.camera_altitude_m()) && m.camera_altitude_m() > 0.0 &&
             m.camera_altitude_m() <= limits::kMaxAltitude,
         "camera altitude out of range");
  c.that(std::isfinite(m.camera_fov_rad()) && m.camera_fov_rad() > 0.0 && m.camera_fov_rad() < kPi,
         "camera angle outside (0, pi)");
  c.that(std::isfinite(m.vmax_mps()) && m.vmax_mps() > 0.0 && m.vmax_mps() <= kMaxSpeed,
         "vmax out of range");
  c.positive(m.umax_radps(), "umax is not positive");
  c.non_negative(m.d_safe_m(), "d_safe is negative");
  enum_from_octet(c, m.avoidance(), &s.uav.avoidance, "avoidance mode out of range");
  enum_from_octet(c, m.beta_shape(), &s.uncertainty.shape, "beta shape out of range");
  c.non_negative(m.beta_hold_s(), "beta hold is negative");
  c.positive(m.beta_rate(), "beta rate is not positive");
  c.non_negative(m.speed_error_mps(), "speed error is negative");
  c.non_negative(m.position_error_m(), "position error is negative");
  enum_from_octet(c, m.search_mode(), &s.estimation.search, "search mode out of range");
  c.non_negative(m.help_age_s(), "help age is negative");
  c.non_negative(m.lane_spacing_m(), "lane spacing is negative");
  c.non_negative(m.lane_margin_m(), "lane margin is negative");
  c.non_negative(m.trajectory_period_s(), "trajectory period is negative");
  enum_from_octet(c, m.terrain_kind(), &s.terrain.kind, "terrain kind out of range");
  c.non_negative(m.z_safe_m(), "z_safe is negative");
  c.non_negative(m.terrain_max_height_m(), "terrain max height is negative");
  const wire::LinkModel& comm = m.comm();
  const auto probability = [](double p) { return std::isfinite(p) && p >= 0.0 && p <= 1.0; };
  c.that(probability(comm.loss()) && probability(comm.burst_loss_good()) &&
             probability(comm.burst_loss_bad()),
         "comm loss probability outside [0, 1]");
  c.that(std::isfinite(comm.burst_mean_length()) &&
             (comm.burst_mean_length() == 0.0 || comm.burst_mean_length() >= 1.0) &&
             std::isfinite(comm.burst_bad_fraction()) && comm.burst_bad_fraction() >= 0.0 &&
             comm.burst_bad_fraction() <= comm.burst_mean_length() / (1.0 + comm.burst_mean_length()),
         "comm burst out of range");
  enum_from_octet(c, comm.range_kind(), &s.comm.range.kind, "comm range kind out of range");
  c.non_negative(comm.range_radius_m(), "comm radius negative");
  c.that(std::isfinite(comm.tx_power_dbm()) && std::isfinite(comm.threshold_dbm()) &&
             std::isfinite(comm.reference_loss_db()),
         "comm power not finite");
  c.positive(comm.path_loss_exponent(), "comm path loss exponent not positive");
  c.non_negative(comm.shadowing_db(), "comm shadowing negative");
  c.that(comm.latency_fixed_ticks() >= 0 && comm.latency_fixed_ticks() <= 1000 &&
             comm.latency_jitter_ticks() >= 0 && comm.latency_jitter_ticks() <= 1000,
         "comm latency out of range");
  c.positive(comm.max_age_s(), "comm max age not positive");
  enum_from_octet(c, comm.radio(), &s.comm.radio, "comm radio delivery out of range");
  c.that(!m.team().empty() && m.team().size() <= kMaxTeam, "team empty or too large");
  c.that(!m.targets().empty() && m.targets().size() <= kMaxTargets, "targets empty or too many");
  if (!c.ok()) return std::nullopt;

  sample.mission_id = m.mission_id();
  sample.rate = m.rate();
  s.name = m.scenario_name();
  s.description = m.description();
  s.source_path = "mission " + m.mission_id();
  s.duration = m.duration_s();
  s.dt = m.dt_s();
  s.seed = m.seed();
  s.region = {m.region_width_m(), m.region_height_m()};
  s.camera = {m.camera_altitude_m(), m.camera_fov_rad()};
  s.uav.vmax = m.vmax_mps();
  s.uav.umax = m.umax_radps();
  s.uav.d_safe = m.d_safe_m();
  s.uncertainty.hold = m.beta_hold_s();
  s.uncertainty.rate = m.beta_rate();
  // estimation.initial stays the default: the priors below carry what the briefing was told.
  s.estimation.speed_error = m.speed_error_mps();
  s.estimation.position_error = m.position_error_m();
  s.estimation.paths_known = m.paths_known();
  s.estimation.help_age = m.help_age_s();
  s.coverage_path = {m.lane_spacing_m(), m.lane_margin_m()};
  s.output.trajectory_period = m.trajectory_period_s();
  s.terrain.z_safe = m.z_safe_m();
  s.terrain.max_height = m.terrain_max_height_m();
  s.comm.enabled = comm.enabled();
  s.comm.loss = comm.loss();
  s.comm.burst = {comm.burst_mean_length(), comm.burst_bad_fraction(), comm.burst_loss_good(),
                  comm.burst_loss_bad()};
  s.comm.range.radius = comm.range_radius_m();
  s.comm.range.tx_power_dbm = comm.tx_power_dbm();
  s.comm.range.reference_loss_db = comm.reference_loss_db();
  s.comm.range.exponent = comm.path_loss_exponent();
  s.comm.range.shadowing_db = comm.shadowing_db();
  s.comm.range.threshold_dbm = comm.threshold_dbm();
  s.comm.latency = {comm.latency_fixed_ticks(), comm.latency_jitter_ticks()};
  s.comm.max_age = comm.max_age_s();
  s.comm.dead_reckoning = comm.dead_reckoning();

  std::set<UavId> uav_ids;
  for (const wire::UavBrief& b : m.team()) {
    if (!c.that(b.id() > 0 && uav_ids.insert(b.id()).second, "UAV id not positive or repeated") ||
        !valid_position(c, b.position_m(), "UAV position not finite") ||
        !c.that(std::isfinite(b.heading_rad()) && std::abs(b.heading_rad()) <= kMaxHeadingRad,
                "UAV heading out of range"))
      return std::nullopt;
    s.uavs.push_back({b.id(), from_wire(b.position_m()), b.heading_rad()});
  }
  std::set<TargetId> target_ids;
  std::size_t path_points = 0;
  for (const wire::TargetBrief& b : m.targets()) {
    if (!c.that(b.id() > 0 && target_ids.insert(b.id()).second,
                "target id not positive or repeated") ||
        !valid_position(c, b.prior_position_m(), "target prior position not finite") ||
        !valid_velocity(c, b.prior_velocity_mps(), "target prior velocity not finite") ||
        !c.that(std::isfinite(b.nominal_speed_mps()) && b.nominal_speed_mps() >= 0.0 &&
                    b.nominal_speed_mps() <= kMaxSpeed,
                "target speed out of range") ||
        !c.that(std::isfinite(b.phase()) && std::isfinite(b.speed_variation()),
                "target phase or speed variation not finite"))
      return std::nullopt;
    TargetSpec t;
    t.id = b.id();
    t.speed = b.nominal_speed_mps();
    t.phase = b.phase();
    t.speed_variation = b.speed_variation();
    if (m.paths_known()) {
      const wire::PathBrief& p = b.path();
      if (!c.that(b.path_known(), "paths are known but a target has none") ||
          !enum_from_octet(c, p.kind(), &t.path.kind, "path kind out of range") ||
          !c.that(p.points_m().size() <= kMaxPathPoints, "path has too many points") ||
          !c.that((path_points += p.points_m().size()) <= limits::kMaxMissionPathPoints,
                  "too many path points over all targets") ||
          !valid_position(c, p.center_m(), "circle centre not finite") ||
          !c.non_negative(p.radius_m(), "circle radius not finite"))
        return std::nullopt;
      for (const wire::Vec2& v : p.points_m()) {
        if (!valid_position(c, v, "path point not finite")) return std::nullopt;
        t.path.points.push_back(from_wire(v));
      }
      t.path.center = from_wire(p.center_m());
      t.path.radius = p.radius_m();
      t.path.clockwise = p.clockwise();
      try {
        TargetPath check(t.path);
      } catch (const std::exception& e) {
        c.fail(std::string("target path invalid: ") + e.what());
        return std::nullopt;
      }
    }
    s.targets.push_back(t);
    mission.priors.push_back(
        {b.id(), from_wire(b.prior_position_m()), from_wire(b.prior_velocity_mps())});
  }
  std::sort(mission.priors.begin(), mission.priors.end(),
            [](const TargetPrior& a, const TargetPrior& b) { return a.target < b.target; });
  return sample;
}

wire::CameraFrame to_wire(const uavcov::CameraFrame& f) {
  wire::CameraFrame w;
  w.uav_id(f.uav);
  w.tick(static_cast<std::uint64_t>(f.tick));
  w.time_s(f.time);
  w.occluded(f.occluded);
  w.seen().reserve(f.seen.size());
  for (const uavcov::Observation& o : f.seen) w.seen().push_back(to_wire(o));
  return w;
}

std::optional<uavcov::CameraFrame> from_wire(const wire::CameraFrame& w, const Expectations& e,
                                             std::string* why) {
  Check c(why);
  if (!c.that(e.mission == nullptr || known_uav(*e.mission, w.uav_id()), "unknown UAV id") ||
      !c.that(w.tick() <= kMaxTick, "tick out of range") ||
      !c.non_negative(w.time_s(), "time not finite") ||
      !c.that(w.occluded() >= 0, "negative occlusion count"))
    return std::nullopt;
  uavcov::CameraFrame f;
  f.uav = w.uav_id();
  f.tick = static_cast<Tick>(w.tick());
  f.time = w.time_s();
  f.occluded = w.occluded();
  if (!observations_from_wire(w.seen(), e, c, &f.seen)) return std::nullopt;
  return f;
}

namespace {

wire::UavState state_to_wire(const uavcov::UavState& s, const std::string& mission_id,
                             std::uint64_t session) {
  wire::UavState w;
  w.uav_id(s.uav);
  w.session(session);
  w.mission_id(mission_id);
  w.tick(static_cast<std::uint64_t>(s.tick));
  w.time_s(s.time);
  w.position_m(to_wire(s.position));
  w.heading(to_wire(s.heading));
  w.speed_mps(s.speed);
  w.turn_rate_radps(s.turn_rate);
  w.pursuit_target(s.pursuit);
  w.pursuit_since_s(s.pursuit_since);
  w.mode(static_cast<std::uint8_t>(s.mode));
  w.observed().reserve(s.observed.size());
  for (const uavcov::Observation& o : s.observed) w.observed().push_back(to_wire(o));
  w.partition(s.partition);
  w.sequence_number(s.sequence);
  return w;
}

std::optional<uavcov::UavState> state_from_wire(const wire::UavState& w, const Expectations& e,
                                                std::string* why) {
  Check c(why);
  const double heading_norm =
      std::sqrt(w.heading().x() * w.heading().x() + w.heading().y() * w.heading().y());
  if (!c.that(e.mission == nullptr || known_uav(*e.mission, w.uav_id()), "unknown UAV id") ||
      !c.that(w.tick() <= kMaxTick, "tick out of range") ||
      !c.non_negative(w.time_s(), "time not finite") ||
      !valid_position(c, w.position_m(), "position not finite or out of range") ||
      !c.that(std::isfinite(heading_norm) && std::abs(heading_norm - 1.0) < 1e-6,
              "heading is not a unit vector") ||
      !c.that(std::isfinite(w.speed_mps()) && std::abs(w.speed_mps()) <= kMaxSpeed,
              "speed not finite or out of range") ||
      !c.finite(w.turn_rate_radps(), "turn rate not finite") ||
      !c.that(w.pursuit_target() == 0 || e.mission == nullptr ||
                  known_target(*e.mission, w.pursuit_target()),
              "pursuit of an unknown target id") ||
      !c.non_negative(w.pursuit_since_s(), "pursuit time not finite") ||
      !c.that(enum_from_number<UavMode>(w.mode()).has_value(), "mode out of range") ||
      !c.that(w.partition().size() <= kMaxTargets &&
                  (w.partition().empty() || e.mission == nullptr ||
                   w.partition().size() == e.mission->priors.size()),
              "partition not of the briefed targets") ||
      !c.that(std::all_of(w.partition().begin(), w.partition().end(),
                          [&](std::int32_t owner) {
                            return owner == 0 || e.mission == nullptr ||
                                   known_uav(*e.mission, owner);
                          }),
              "partition names an unknown UAV"))
    return std::nullopt;
  uavcov::UavState s;
  s.uav = w.uav_id();
  s.tick = static_cast<Tick>(w.tick());
  s.time = w.time_s();
  s.position = from_wire(w.position_m());
  s.heading = from_wire(w.heading());
  s.speed = w.speed_mps();
  s.turn_rate = w.turn_rate_radps();
  s.pursuit = w.pursuit_target();
  s.pursuit_since = w.pursuit_since_s();
  s.mode = static_cast<UavMode>(w.mode());
  s.partition = w.partition();
  s.sequence = w.sequence_number();
  if (!observations_from_wire(w.observed(), e, c, &s.observed)) return std::nullopt;
  return s;
}

}  // namespace

wire::UavState to_wire(const StateSample& s) {
  return state_to_wire(s.state, s.mission_id, s.session);
}

std::optional<StateSample> from_wire(const wire::UavState& w, const Expectations& e,
                                     std::string* why) {
  auto s = state_from_wire(w, e, why);
  if (!s) return std::nullopt;
  return StateSample{w.mission_id(), w.session(), std::move(*s)};
}

wire::BeliefSnapshot to_wire(const BeliefSample& sample) {
  const uavcov::BeliefSnapshot& b = sample.snapshot;
  const std::string& mission_id = sample.mission_id;
  wire::BeliefSnapshot w;
  w.uav_id(b.uav);
  w.mission_id(mission_id);
  w.time_s(b.time);
  w.targets().reserve(b.targets.size());
  for (const TargetBeliefEntry& e : b.targets) {
    wire::TargetBelief t;
    t.target_id(e.target);
    t.last_seen_s(e.last_seen);
    t.measurement(to_wire(e.measurement));
    t.observer(e.observer);
    w.targets().push_back(t);
  }
  w.links().reserve(b.links.size());
  for (const uavcov::LinkReceipt& r : b.links) {
    wire::LinkReceipt l;
    l.from_uav(r.from);
    l.first_sequence(r.first_sequence);
    l.newest_sequence(r.newest_sequence);
    l.received(r.received);
    l.longest_outage_ticks(r.longest_outage);
    l.age_ticks().assign(r.age_ticks.begin(), r.age_ticks.end());
    w.links().push_back(l);
  }
  w.dropped(counts_to_wire(sample.dropped));
  w.faults(counts_to_wire(sample.faults));
  return w;
}

std::optional<BeliefSample> from_wire(const wire::BeliefSnapshot& w, const Expectations& e,
                                      std::string* why) {
  Check c(why);
  if (!c.that(e.mission == nullptr || known_uav(*e.mission, w.uav_id()), "unknown UAV id") ||
      !c.non_negative(w.time_s(), "time not finite") ||
      !c.that(w.targets().size() <= kMaxTargets, "too many targets"))
    return std::nullopt;
  uavcov::BeliefSnapshot b;
  b.uav = w.uav_id();
  b.time = w.time_s();
  b.targets.reserve(w.targets().size());
  for (const wire::TargetBelief& t : w.targets()) {
    auto m = from_wire(t.measurement(), e, c);
    if (!m || !c.that(m->target == t.target_id(), "measurement of another target") ||
        !c.that(t.last_seen_s() == m->time, "last seen differs from the measurement time") ||
        !c.that(t.observer() >= 0 &&
                    (t.observer() == 0 || e.mission == nullptr || known_uav(*e.mission, t.observer())),
                "unknown observer id"))
      return std::nullopt;
    b.targets.push_back({t.target_id(), t.last_seen_s(), *m, t.observer()});
  }
  if (!c.that(w.links().size() <= kMaxTeam, "too many links")) return std::nullopt;
  std::set<UavId> senders;
  for (const wire::LinkReceipt& l : w.links()) {
    if (!c.that(l.from_uav() > 0 && l.from_uav() != w.uav_id() && senders.insert(l.from_uav()).second &&
                    (e.mission == nullptr || known_uav(*e.mission, l.from_uav())),
                "link from an unknown, repeated or own UAV id") ||
        !c.that(l.first_sequence() <= l.newest_sequence() &&
                    l.received() <= l.newest_sequence() - l.first_sequence() + 1 &&
                    l.longest_outage_ticks() >= 0 && l.age_ticks().size() <= kAgeBins,
                "link counts inconsistent"))
      return std::nullopt;
    b.links.push_back({l.from_uav(), l.first_sequence(), l.newest_sequence(), l.received(),
                       l.longest_outage_ticks(),
                       std::vector<std::uint32_t>(l.age_ticks().begin(), l.age_ticks().end())});
  }
  BeliefSample sample{w.mission_id(), std::move(b), {}, {}};
  if (!counts_from_wire(w.dropped(), c, &sample.dropped) ||
      !counts_from_wire(w.faults(), c, &sample.faults))
    return std::nullopt;
  return sample;
}

wire::Clock to_wire(const ClockSample& c) {
  const std::string& mission_id = c.mission_id;
  wire::Clock w;
  w.mission_id(mission_id);
  w.tick(static_cast<std::uint64_t>(c.tick));
  w.time_s(c.time);
  w.finished(c.finished);
  w.barrier_timeouts(c.barrier_timeouts);
  w.states().reserve(c.states.size());
  for (const uavcov::UavState& s : c.states) w.states().push_back(state_to_wire(s, mission_id, 0));
  w.frames().reserve(c.frames.size());
  for (const uavcov::CameraFrame& f : c.frames) w.frames().push_back(to_wire(f));
  w.dropped(counts_to_wire(c.dropped));
  return w;
}

std::optional<ClockSample> from_wire(const wire::Clock& w, const Expectations& e,
                                     std::string* why) {
  Check c(why);
  if (!c.that(w.tick() <= kMaxTick, "tick out of range") ||
      !c.non_negative(w.time_s(), "time not finite") ||
      !c.that(w.states().size() <= kMaxTeam && w.frames().size() <= kMaxTeam, "too many UAVs"))
    return std::nullopt;
  ClockSample tick;
  tick.mission_id = w.mission_id();
  tick.tick = static_cast<Tick>(w.tick());
  tick.time = w.time_s();
  tick.finished = w.finished();
  tick.barrier_timeouts = w.barrier_timeouts();
  tick.states.reserve(w.states().size());
  UavIds with_state(w.states().size());
  for (const wire::UavState& ws : w.states()) {
    auto s = state_from_wire(ws, e, why);
    if (!s) return std::nullopt;
    if (!c.that(s->tick <= tick.tick, "a state from the future") ||
        !c.that(with_state.add(s->uav), "two states of one UAV"))
      return std::nullopt;
    tick.states.push_back(std::move(*s));
  }
  tick.frames.reserve(e.only_frame_of != 0 ? 1 : w.frames().size());
  UavIds with_frame(w.frames().size());
  for (const wire::CameraFrame& wf : w.frames()) {
    if (e.only_frame_of != 0 && wf.uav_id() != e.only_frame_of) {
      // Another UAV's frame, which this reader does not want: its id and tick only.
      if (!c.that(e.mission == nullptr || known_uav(*e.mission, wf.uav_id()), "unknown UAV id") ||
          !c.that(wf.tick() == static_cast<std::uint64_t>(tick.tick),
                  "a camera frame of another tick") ||
          !c.that(with_frame.add(wf.uav_id()), "two camera frames of one UAV"))
        return std::nullopt;
      continue;
    }
    auto f = from_wire(wf, e, why);
    if (!f) return std::nullopt;
    if (!c.that(f->tick == tick.tick, "a camera frame of another tick") ||
        !c.that(with_frame.add(f->uav), "two camera frames of one UAV"))
      return std::nullopt;
    tick.frames.push_back(std::move(*f));
  }
  if (!counts_from_wire(w.dropped(), c, &tick.dropped)) return std::nullopt;
  return tick;
}

wire::TruthFrame to_wire(const TruthSample& sample) {
  const std::vector<uavcov::TargetTruth>& truth = sample.targets;
  wire::TruthFrame w;
  w.mission_id(sample.mission_id);
  w.tick(static_cast<std::uint64_t>(sample.tick));
  w.time_s(sample.time);
  w.targets().reserve(truth.size());
  for (const uavcov::TargetTruth& t : truth) {
    wire::TargetTruth row;
    row.target_id(t.target);
    row.x_m(t.position.x());
    row.y_m(t.position.y());
    row.z_m(t.position.z());
    row.velocity_mps(to_wire(t.velocity));
    w.targets().push_back(row);
  }
  return w;
}

std::optional<TruthSample> from_wire(const wire::TruthFrame& w, const Expectations& e,
                                     std::string* why) {
  Check c(why);
  if (!c.that(w.tick() <= kMaxTick, "tick out of range") ||
      !c.non_negative(w.time_s(), "time not finite") ||
      !c.that(w.targets().size() <= kMaxTargets, "too many targets") ||
      !c.that(e.mission == nullptr || w.targets().size() == e.mission->priors.size(),
              "not one row per target of the mission"))
    return std::nullopt;
  std::vector<uavcov::TargetTruth> out;
  out.reserve(w.targets().size());
  for (const wire::TargetTruth& t : w.targets()) {
    if (!c.that(e.mission == nullptr || known_target(*e.mission, t.target_id()),
                "unknown target id") ||
        !c.coordinate(t.x_m(), "x not finite") || !c.coordinate(t.y_m(), "y not finite") ||
        !c.coordinate(t.z_m(), "z not finite") ||
        !valid_velocity(c, t.velocity_mps(), "velocity not finite"))
      return std::nullopt;
    out.push_back({t.target_id(), static_cast<Tick>(w.tick()), w.time_s(),
                   uavcov::Vec3(t.x_m(), t.y_m(), t.z_m()), from_wire(t.velocity_mps())});
  }
  std::sort(out.begin(), out.end(),
            [](const uavcov::TargetTruth& a, const uavcov::TargetTruth& b) { return a.target < b.target; });
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (!c.that(out[i].target != out[i - 1].target, "two rows of one target")) return std::nullopt;
  }
  return TruthSample{w.mission_id(), static_cast<Tick>(w.tick()), w.time_s(), std::move(out)};
}

}  // namespace uavcov::wire
