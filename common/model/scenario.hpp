#pragma once
// The scenario model: everything a mission needs, in SI units (metres, seconds, radians).
// Loaded from YAML by scenario_loader.hpp; the schema is documented in docs/scenario.md.
#include "enum_table.hpp"
#include "types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace uavcov {

enum class Algorithm {
  single_uav,     // the paper's Algorithm 1
  gamma_matrix,   // Algorithm 2: greedy matching on the N-by-M matrix of gamma
  voronoi,        // Algorithm 3: pursuit target chosen inside the own Voronoi cell
  coverage_path,  // the figure 7 baseline: a boustrophedon path, no target selection
  rollout,        // ours: each candidate scored by playing the team ahead (rollout_planner.hpp)
};
// Adding an algorithm: its enumerator and row here, its own file in navigation/, and its row in
// navigation/algorithm_registry.cpp (docs/architecture.md walks through rollout's).
template <>
struct EnumTable<Algorithm> {
  static constexpr std::array table = {
      EnumName<Algorithm>{Algorithm::single_uav, "single"},
      EnumName<Algorithm>{Algorithm::gamma_matrix, "gamma_matrix"},
      EnumName<Algorithm>{Algorithm::voronoi, "voronoi"},
      EnumName<Algorithm>{Algorithm::coverage_path, "coverage_path"},
      EnumName<Algorithm>{Algorithm::rollout, "rollout"},
  };
};

// Shape of the uncertainty beta after the hold time T (condition (13) holds for each).
enum class BetaShape {
  linear,       // (14): t - t1 - T
  quadratic,    // rate (t - t1 - T)^2: slow at first, then fast
  exponential,  // exp(rate (t - t1 - T)) - 1
};
template <>
struct EnumTable<BetaShape> {
  static constexpr std::array table = {
      EnumName<BetaShape>{BetaShape::linear, "linear"},
      EnumName<BetaShape>{BetaShape::quadratic, "quadratic"},
      EnumName<BetaShape>{BetaShape::exponential, "exponential"},
  };
};

enum class PathKind {
  polyline,        // open: the target stops at the last point
  loop,            // closed polyline: the last point joins the first
  back_and_forth,  // open polyline travelled forwards, then backwards, forever
  circle,          // centre and radius, counter-clockwise unless clockwise is set
};
template <>
struct EnumTable<PathKind> {
  static constexpr std::array table = {
      EnumName<PathKind>{PathKind::polyline, "polyline"},
      EnumName<PathKind>{PathKind::loop, "loop"},
      EnumName<PathKind>{PathKind::back_and_forth, "back_and_forth"},
      EnumName<PathKind>{PathKind::circle, "circle"},
  };
};

// How UAVs keep apart. The paper's rule (section 4.3): within d_safe the larger id yields, by
// holding or backing away, and the smaller id carries on, so a pair can come closer than
// d_safe. keep_apart: from a little beyond d_safe (keep_apart_trigger) neither UAV of a pair
// moves closer to the other, and the larger id backs away: no pair comes closer than d_safe.
enum class AvoidanceMode { hold, back_away, keep_apart };
template <>
struct EnumTable<AvoidanceMode> {
  static constexpr std::array table = {
      EnumName<AvoidanceMode>{AvoidanceMode::hold, "hold"},
      EnumName<AvoidanceMode>{AvoidanceMode::back_away, "back_away"},
      EnumName<AvoidanceMode>{AvoidanceMode::keep_apart, "keep_apart"},
  };
};

// The UAVs' knowledge of the targets at t = 0 (the mission briefing): each target's position
// and velocity measured as the camera would measure them (errors up to position_error and
// epsilon, the paper's section 3), or the exact true state.
enum class InitialBelief { measured, exact };
template <>
struct EnumTable<InitialBelief> {
  static constexpr std::array table = {
      EnumName<InitialBelief>{InitialBelief::measured, "measured"},
      EnumName<InitialBelief>{InitialBelief::exact, "exact"},
  };
};

// Who searches for a lost target (paths unknown), and how: the UAV that lost it alone, or the
// team, a teammate whose own targets can wait joining the search (navigation/team_search.hpp),
// both flying expanding squares; or the team sweeping the set the target can have reached
// (`front`, navigation/search_front.hpp), or where it most likely is (`likely`, the same file).
enum class SearchMode { alone, team, front, likely };
template <>
struct EnumTable<SearchMode> {
  static constexpr std::array table = {
      EnumName<SearchMode>{SearchMode::alone, "alone"},
      EnumName<SearchMode>{SearchMode::team, "team"},
      EnumName<SearchMode>{SearchMode::front, "front"},
      EnumName<SearchMode>{SearchMode::likely, "likely"},
  };
};

enum class TerrainKind { flat, procedural, grid_file };
template <>
struct EnumTable<TerrainKind> {
  static constexpr std::array table = {
      EnumName<TerrainKind>{TerrainKind::flat, "flat"},
      EnumName<TerrainKind>{TerrainKind::procedural, "procedural"},
      EnumName<TerrainKind>{TerrainKind::grid_file, "grid"},
  };
};

struct RegionSpec {
  double width = 100.0;   // x extent from 0, m
  double height = 100.0;  // y extent from 0, m

  bool operator==(const RegionSpec&) const = default;
};

struct PathSpec {
  PathKind kind = PathKind::loop;
  std::vector<Vec2> points;  // polyline, loop, back_and_forth
  Vec2 center = Vec2::Zero();  // circle
  double radius = 0.0;         // circle, m
  bool clockwise = false;      // circle

  bool operator==(const PathSpec&) const = default;
};

// How a target moves: along a fixed path (the paper), or not on any fixed path.
enum class MotionKind {
  path,         // along `path` at about constant speed
  random_walk,  // straight legs of random heading and speed, reflected at the region's edges
  roads,        // along the edges of the scenario's road network, turning at random at nodes
};
template <>
struct EnumTable<MotionKind> {
  static constexpr std::array table = {
      EnumName<MotionKind>{MotionKind::path, "path"},
      EnumName<MotionKind>{MotionKind::random_walk, "random_walk"},
      EnumName<MotionKind>{MotionKind::roads, "roads"},
  };
};

struct MotionSpec {
  MotionKind kind = MotionKind::path;
  // random_walk
  Vec2 start = Vec2::Zero();  // m
  double speed_max = 0.3;     // m/s: every leg's speed is uniform in [speed_max / 2, speed_max]
  double turn_sigma = 0.5;    // rad: standard deviation of the heading change between legs
  double leg_time = 5.0;      // s: duration of one straight leg
  // roads
  int start_node = 0;         // index into roads.nodes

  bool operator==(const MotionSpec&) const = default;
};

// A road graph for `motion: {kind: roads}` targets: undirected edges between nodes.
struct RoadNetwork {
  std::vector<Vec2> nodes;                  // m
  std::vector<std::pair<int, int>> edges;   // node indices

  bool operator==(const RoadNetwork&) const = default;
};

struct TargetSpec {
  TargetId id = 0;
  MotionSpec motion;
  PathSpec path;                 // motion.kind == path
  double speed = 0.2;            // nominal speed along the path, m/s
  double phase = 0.0;            // start position as a fraction [0, 1) of the path's period
  double speed_variation = 0.1;  // the speed is "about constant": +- this fraction, seeded

  bool operator==(const TargetSpec&) const = default;
};

struct UavSpec {
  UavId id = 0;
  Vec2 position = Vec2::Zero();  // m
  double heading = 0.0;          // rad, from +x counter-clockwise

  bool operator==(const UavSpec&) const = default;
};

struct UavLimits {
  double vmax = 1.0;     // m/s, (3)
  double umax = 0.2;     // rad/s, (3): |u| bounds the turn rate of the unit heading
  double d_safe = 5.0;   // m, collision-avoidance distance of Algorithm 2
  AvoidanceMode avoidance = AvoidanceMode::keep_apart;

  bool operator==(const UavLimits&) const = default;
};

struct CameraSpec {
  double altitude = 20.0;        // Z, m above the datum z = 0
  double fov = kPi / 2.0;        // alpha, rad, in (0, pi)

  bool operator==(const CameraSpec&) const = default;
};

struct UncertaintySpec {
  BetaShape shape = BetaShape::linear;
  double hold = 10.0;  // T, s
  double rate = 0.1;   // exponential: 1/s; quadratic: 1/s (beta = rate * s^2)

  bool operator==(const UncertaintySpec&) const = default;
};

struct EstimationSpec {
  double speed_error = 0.1;     // epsilon, m/s: bound of the measured speed error
  double position_error = 0.0;  // m: bound of the measured position error
  bool paths_known = true;      // the paper's assumption
  InitialBelief initial = InitialBelief::measured;
  SearchMode search = SearchMode::team;
  double help_age = 0.0;  // s: a UAV helps a search only while its own targets are younger; 0: no bound

  bool operator==(const EstimationSpec&) const = default;
};

struct TerrainSpec {
  TerrainKind kind = TerrainKind::flat;
  double z_safe = 5.0;  // Z_safe of (21), m
  // procedural
  std::uint64_t seed = 1;
  int hills = 6;
  double max_height = 8.0;     // m
  double hill_radius = 15.0;   // m
  int ridges = 0;
  double resolution = 1.0;     // grid cell size, m
  // grid_file (.asc or GeoTIFF), resolved against the scenario file's folder
  std::string file;
  double height_scale = 1.0;
  double height_offset = 0.0;

  bool operator==(const TerrainSpec&) const = default;
};

struct CoveragePathSpec {
  double lane_spacing = 0.0;  // m; 0 means 2 R (footprints of adjacent lanes touch)
  double margin = 0.0;        // m; 0 means R (the first lane is R from the edge)

  bool operator==(const CoveragePathSpec&) const = default;
};

struct OutputSpec {
  double trajectory_period = 0.0;  // s between trajectory rows; 0 means every tick

  bool operator==(const OutputSpec&) const = default;
};

// How a teammate's distance decides delivery (comm.range).
enum class RangeKind {
  none,          // distance plays no part
  disk,          // delivered within `radius`, never beyond
  log_distance,  // received power from a log-distance path loss with shadowing, against a threshold
};
template <>
struct EnumTable<RangeKind> {
  static constexpr std::array table = {
      EnumName<RangeKind>{RangeKind::none, "none"},
      EnumName<RangeKind>{RangeKind::disk, "disk"},
      EnumName<RangeKind>{RangeKind::log_distance, "log_distance"},
  };
};

// Gilbert-Elliott bursts: a two-state chain per directed link, one step per tick.
struct BurstSpec {
  double mean_length = 0.0;   // ticks a bad spell lasts on average (1 / P(bad -> good)); 0: no bursts
  double bad_fraction = 0.0;  // long-run fraction of ticks in the bad state, [0, 1)
  double loss_good = 0.0;     // loss probability in the good state
  double loss_bad = 1.0;      // loss probability in the bad state

  bool operator==(const BurstSpec&) const = default;
};

struct RangeSpec {
  RangeKind kind = RangeKind::none;
  double radius = 0.0;              // disk, m
  double tx_power_dbm = 20.0;       // log_distance: transmitted power
  double reference_loss_db = 40.0;  // path loss at the reference distance of 1 m
  double exponent = 3.0;            // path loss exponent n
  double shadowing_db = 0.0;        // standard deviation of the log-normal shadowing
  double threshold_dbm = -80.0;     // received power below this is lost

  bool operator==(const RangeSpec&) const = default;
};

// What the radio does with a UAV state it could not deliver at once (real time; DDS QoS).
enum class RadioDelivery {
  reliable,     // repaired: a lost packet comes late (the default)
  best_effort,  // not repaired: a lost packet is lost
};
template <>
struct EnumTable<RadioDelivery> {
  static constexpr std::array table = {
      EnumName<RadioDelivery>{RadioDelivery::reliable, "reliable"},
      EnumName<RadioDelivery>{RadioDelivery::best_effort, "best_effort"},
  };
};

struct LatencySpec {
  int fixed_ticks = 0;   // every state is held this many ticks
  int jitter_ticks = 0;  // plus a uniform 0 ... jitter_ticks more

  bool operator==(const LatencySpec&) const = default;
};

// What the links between UAVs do to the states and belief snapshots they exchange (docs/scenario.md
// "comm", common/model/link_model.hpp). Absent: the paper's perfect links, as before.
struct CommSpec {
  bool enabled = false;   // a comm: section was given
  double loss = 0.0;      // independent loss probability per message and directed link
  BurstSpec burst;
  RangeSpec range;
  LatencySpec latency;
  // s: a teammate's state older than this is not used. A silent teammate keeps flying its cell,
  // so its last state stays a better guess than none for a long time (docs/reliability.md
  // "Loss curves": 30 s against 1.5 s under bursts and short radio range).
  double max_age = 30.0;
  bool dead_reckoning = true;   // a teammate's old state is flown forward to now
  RadioDelivery radio = RadioDelivery::reliable;  // real time: the QoS of the UAV states

  bool operator==(const CommSpec&) const = default;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_path;  // file it was loaded from, for messages and relative paths
  double duration = 500.0;  // s
  double dt = 0.1;          // delta, the sampling time, s
  std::uint64_t seed = 1;
  Algorithm algorithm = Algorithm::voronoi;
  RegionSpec region;
  TerrainSpec terrain;
  CameraSpec camera;
  UavLimits uav;
  UncertaintySpec uncertainty;
  EstimationSpec estimation;
  CoveragePathSpec coverage_path;
  OutputSpec output;
  CommSpec comm;
  std::vector<UavSpec> uavs;
  std::vector<TargetSpec> targets;
  RoadNetwork roads;

  // Number of ticks after tick 0; tick k is at time k * dt.
  Tick tick_count() const;
  double time_of(Tick k) const { return static_cast<double>(k) * dt; }

  bool operator==(const Scenario&) const = default;
};

// The names written in scenario files (the tables above).
inline const char* to_string(Algorithm a) { return enum_name(a); }
inline const char* to_string(BetaShape s) { return enum_name(s); }
inline const char* to_string(PathKind k) { return enum_name(k); }
inline const char* to_string(MotionKind k) { return enum_name(k); }
inline const char* to_string(AvoidanceMode m) { return enum_name(m); }
inline const char* to_string(InitialBelief b) { return enum_name(b); }
inline const char* to_string(SearchMode m) { return enum_name(m); }
inline const char* to_string(TerrainKind k) { return enum_name(k); }
inline const char* to_string(RangeKind k) { return enum_name(k); }

}  // namespace uavcov
