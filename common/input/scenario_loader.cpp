#include "scenario_loader.hpp"

#include "camera.hpp"
#include "grid_terrain.hpp"
#include "input_file.hpp"
#include "limits.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

namespace uavcov {

namespace {

std::string format_what(const std::string& file, int line, const std::string& key,
                        const std::string& expected, const std::string& found,
                        const std::string& override_text) {
  std::string out = file;
  if (!override_text.empty()) {
    out += ": --set " + override_text;
  } else if (line > 0) {
    out += ":" + std::to_string(line);
  }
  if (!key.empty()) out += ": " + key;
  out += ": expected " + expected;
  out += found.empty() ? std::string(", got nothing") : ", got '" + found + "'";
  return out;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, std::string key, std::string expected,
                             std::string found, std::string override_text)
    : std::runtime_error(format_what(file, line, key, expected, found, override_text)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      expected_(std::move(expected)),
      found_(std::move(found)),
      override_(std::move(override_text)) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Longer renderings of a value are cut: the line number locates the rest.
constexpr std::size_t kFoundMax = 60;

// ---- reverse of the to_string functions ---------------------------------------------------

// A `motion:` map names only the motions off a fixed path (kind path is written as a `path:` map).
constexpr std::array kMotionChoices = {MotionKind::random_walk, MotionKind::roads};

std::string motion_choices() {
  std::string out = "one of ";
  for (std::size_t i = 0; i < kMotionChoices.size(); ++i) {
    out += (i > 0 ? " | " : "") + std::string(to_string(kMotionChoices[i]));
  }
  return out;
}

// ---- scalar text ----------------------------------------------------------------------------

std::string num(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string point_text(const Vec2& p) { return "[" + num(p.x()) + ", " + num(p.y()) + "]"; }

// A plain (unquoted, untagged) scalar: only these may be numbers or booleans, so that "5" in
// quotes is reported as the string it is rather than silently converted.
bool is_plain(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "?"; }

std::optional<double> to_double(std::string_view s) {
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "+.Inf" || s == "+.INF") {
    return kInf;
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return -kInf;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (s.size() > 1 && s.front() == '+' && s[1] != '-') s.remove_prefix(1);
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '-' ||
                     s.front() == '.')) {
    return std::nullopt;  // also keeps from_chars' own "inf"/"nan" spellings out
  }
  double x = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

template <typename Int>
std::optional<Int> to_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  Int x{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || r.ec != std::errc{} || r.ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

// One-line rendering of what the file holds at a node, for "got '...'".
void render_into(const YAML::Node& n, std::string& out) {
  if (out.size() > kFoundMax) return;
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: out += "null"; break;
    case YAML::NodeType::Scalar: out += is_plain(n) ? n.Scalar() : "\"" + n.Scalar() + "\""; break;
    case YAML::NodeType::Sequence: {
      out += "[";
      bool first = true;
      for (const auto& e : n) {
        if (!first) out += ", ";
        render_into(e, out);
        first = false;
        if (out.size() > kFoundMax) break;
      }
      out += "]";
      break;
    }
    case YAML::NodeType::Map: {
      out += "{";
      bool first = true;
      for (auto it = n.begin(); it != n.end(); ++it) {
        if (!first) out += ", ";
        render_into(it->first, out);
        out += ": ";
        render_into(it->second, out);
        first = false;
        if (out.size() > kFoundMax) break;
      }
      out += "}";
      break;
    }
  }
}

std::string render(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return {};
  std::string out;
  render_into(n, out);
  if (out.size() > kFoundMax) out = out.substr(0, kFoundMax - 3) + "...";
  return out;
}

int line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

// ---- locations and overrides ---------------------------------------------------------------

struct Loc {
  std::string path;        // "targets[2].path.points[1]"; empty for the document itself
  int line = 0;            // 1-based; 0 unknown
  bool defaulted = false;  // the key is absent and its default is being checked
};

Loc child(const Loc& parent, std::string_view key, int line) {
  Loc l;
  l.path = parent.path.empty() ? std::string(key) : parent.path + "." + std::string(key);
  l.line = line;
  return l;
}

Loc element(const Loc& parent, std::size_t i, const YAML::Node& n) {
  Loc l;
  l.path = parent.path + "[" + std::to_string(i) + "]";
  l.line = line_of(n) > 0 ? line_of(n) : parent.line;
  return l;
}

Loc absent(const Loc& parent, std::string_view key) {
  Loc l = child(parent, key, parent.line);
  l.defaulted = true;
  return l;
}

// An applied --set: its text and the tree paths whose content it wrote (the target key and
// any map it had to create on the way), so that errors there name the override.
struct AppliedOverride {
  std::string text;
  std::vector<std::string> owned;
};

// p is o or lies inside it.
bool within(std::string_view p, std::string_view o) {
  if (p.size() < o.size() || p.substr(0, o.size()) != o) return false;
  return p.size() == o.size() || p[o.size()] == '.' || p[o.size()] == '[';
}

struct Entry {
  std::string key;
  YAML::Node value;
  Loc loc;
};

struct Field {
  std::string_view key;
  std::function<void(const Entry&)> handle;
  // Non-null: the key is required, and this is the expected-text when it is missing.
  const char* required = nullptr;
};

struct Bounds {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
};
constexpr Bounds kAnyNumber{-kInf, kInf, true, true};
constexpr Bounds kPositive{0.0, kInf, true, true};
constexpr Bounds kNonNegative{0.0, kInf, false, true};
constexpr Bounds kFraction{0.0, 1.0, false, true};  // [0, 1)
constexpr Bounds kFovDeg{0.0, 180.0, true, true};
constexpr Bounds kProbability{0.0, 1.0, false, false};  // [0, 1]
// Magnitudes the wire carries (limits.hpp): a scenario beyond them would not fly distributed.
constexpr Bounds kRegionSize{0.0, limits::kMaxRegion, true, false};
constexpr Bounds kSpeedLimit{0.0, limits::kMaxSpeed, true, false};
constexpr Bounds kAltitude{0.0, limits::kMaxAltitude, true, false};
constexpr Bounds kHeight{0.0, limits::kMaxAltitude, false, false};
constexpr Bounds kSignedHeight{-limits::kMaxAltitude, limits::kMaxAltitude, false, false};
constexpr Bounds kHeadingDeg{-limits::kMaxHeadingDeg, limits::kMaxHeadingDeg, false, false};
constexpr Bounds kDistance{0.0, limits::kMaxRegion, false, false};

bool inside(double x, const Bounds& b) {
  if (!std::isfinite(x)) return false;
  const bool lo_ok = b.lo_open ? x > b.lo : x >= b.lo;
  const bool hi_ok = b.hi_open ? x < b.hi : x <= b.hi;
  return lo_ok && hi_ok;
}

std::string describe(const Bounds& b, std::string_view unit) {
  std::string out;
  if (b.lo == -kInf && b.hi == kInf) {
    out = "a finite number";
  } else if (b.lo == 0.0 && b.hi == kInf) {
    out = b.lo_open ? "a positive number" : "a non-negative number";
  } else {
    out = std::string("a number in ") + (b.lo_open ? "(" : "[") + num(b.lo) + ", " + num(b.hi) +
          (b.hi_open ? ")" : "]");
  }
  if (!unit.empty()) out += " (" + std::string(unit) + ")";
  return out;
}

// Where the values that cross-section checks need came from.
struct TargetWhere {
  Loc speed;
  Loc motion;
  Loc start;
  Loc start_node;
  Loc speed_max;
  Loc path;
  std::vector<Loc> points;
  Loc center;
  Loc radius;
};
struct Where {
  Loc dt;
  Loc fov;
  Loc hills;
  Loc resolution;
  Loc lane_spacing;
  Loc trajectory_period;
  Loc targets_list;
  Loc team;
  std::vector<Loc> uav_position;
  std::vector<TargetWhere> targets;
  Loc estimation_paths_known;
  Loc roads;
  std::vector<Loc> road_nodes;
  std::vector<Loc> road_edges;
};

// ---- the reader -----------------------------------------------------------------------------

class Reader {
 public:
  Reader(std::string file, std::vector<AppliedOverride> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  Scenario read(const YAML::Node& root) {
    Scenario s;
    s.source_path = file_;
    const Loc top;  // missing top-level keys have no line to point at
    where_.dt = absent(top, "dt");
    where_.estimation_paths_known = absent(absent(top, "estimation"), "paths_known");
    where_.roads = absent(top, "roads");
    where_.fov = absent(absent(top, "camera"), "fov_deg");
    where_.hills = absent(absent(top, "terrain"), "hills");
    where_.resolution = absent(absent(top, "terrain"), "resolution");
    where_.lane_spacing = absent(absent(top, "coverage_path"), "lane_spacing");
    where_.trajectory_period = absent(absent(top, "output"), "trajectory_period");
    read_map(root, top,
             {
                 {"name", [&](const Entry& e) { s.name = text(e, false); },
                  "a non-empty string (required)"},
                 {"description", [&](const Entry& e) { s.description = text(e, true); }},
                 {"duration", [&](const Entry& e) { s.duration = number(e, kPositive, "s"); }},
                 {"dt",
                  [&](const Entry& e) {
                    s.dt = number(e, kPositive, "s");
                    where_.dt = e.loc;
                  }},
                 {"seed", [&](const Entry& e) { s.seed = unsigned_integer(e); }},
                 {"algorithm",
                  [&](const Entry& e) { s.algorithm = choice<Algorithm>(e); }},
                 {"region", [&](const Entry& e) { s.region = read_region(e); }},
                 {"terrain", [&](const Entry& e) { s.terrain = read_terrain(e); }},
                 {"camera", [&](const Entry& e) { s.camera = read_camera(e); }},
                 {"uav", [&](const Entry& e) { s.uav = read_uav_limits(e); }},
                 {"uncertainty", [&](const Entry& e) { s.uncertainty = read_uncertainty(e); }},
                 {"estimation", [&](const Entry& e) { s.estimation = read_estimation(e); }},
                 {"coverage_path", [&](const Entry& e) { s.coverage_path = read_coverage(e); }},
                 {"output", [&](const Entry& e) { s.output = read_output(e); }},
                 {"comm", [&](const Entry& e) { s.comm = read_comm(e); }},
                 {"team", [&](const Entry& e) { s.uavs = read_team(e); },
                  "a non-empty sequence of UAVs (required)"},
                 {"targets", [&](const Entry& e) { s.targets = read_targets(e); },
                  "a non-empty sequence of targets (required)"},
                 {"roads", [&](const Entry& e) { s.roads = read_roads(e); }},
             });
    check_across(s);
    return s;
  }

 private:
  [[noreturn]] void fail(const Loc& at, const std::string& expected, const std::string& found,
                         std::initializer_list<std::string_view> related = {}) const {
    // The latest override wins, as it does when the overrides are applied.
    for (auto ov = overrides_.rbegin(); ov != overrides_.rend(); ++ov) {
      for (const std::string& owned : ov->owned) {
        bool hit = within(at.path, owned);
        for (std::string_view r : related) {
          hit = hit || (!r.empty() && (within(r, owned) || within(owned, r)));
        }
        if (hit) throw ScenarioError(file_, 0, at.path, expected, found, ov->text);
      }
    }
    throw ScenarioError(file_, at.line, at.path, expected, found);
  }

  static std::string key_list(const std::vector<Field>& fields) {
    std::string out;
    for (const Field& f : fields) out += (out.empty() ? "" : ", ") + std::string(f.key);
    return out;
  }

  // Reads one map: every key must be one of fields, each at most once; entries are handled
  // in document order so that the error reported is the first one in the file. A null node
  // (a key with nothing after it) reads as an empty map. kind_path names the key that chose
  // the allowed set, so that an unknown key caused by a --set of the kind names that override.
  void read_map(const YAML::Node& node, const Loc& loc, const std::vector<Field>& fields,
                std::string_view kind_path = {}) const {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      fail(loc, "a map with keys " + key_list(fields), render(node));
    }
    std::map<std::string, int, std::less<>> seen;
    if (node.IsMap()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        const YAML::Node k = it->first;  // a copy: it-> hands out a temporary
        if (!k.IsScalar()) {
          fail(Loc{loc.path, line_of(k), false}, "a plain key, one of " + key_list(fields),
               render(k));
        }
        const std::string key = k.Scalar();
        const Loc at = child(loc, key, line_of(k) > 0 ? line_of(k) : loc.line);
        const auto f = std::find_if(fields.begin(), fields.end(),
                                    [&](const Field& x) { return x.key == key; });
        if (f == fields.end()) fail(at, "one of the keys " + key_list(fields), key, {kind_path});
        if (const auto dup = seen.find(key); dup != seen.end()) {
          fail(at,
               "each key at most once (" + key + " is already given on line " +
                   std::to_string(dup->second) + ")",
               key);
        }
        seen.emplace(key, at.line);
        f->handle(Entry{key, it->second, at});
      }
    }
    for (const Field& f : fields) {
      if (f.required != nullptr && seen.find(f.key) == seen.end()) {
        fail(child(loc, f.key, loc.line), f.required, "", {kind_path});
      }
    }
  }

  // ---- typed values ----

  double number(const YAML::Node& n, const Loc& at, const Bounds& b, std::string_view unit) const {
    const std::optional<double> x = is_plain(n) ? to_double(n.Scalar()) : std::nullopt;
    if (!x || !inside(*x, b)) fail(at, describe(b, unit), render(n));
    return *x;
  }
  double number(const Entry& e, const Bounds& b, std::string_view unit) const {
    return number(e.value, e.loc, b, unit);
  }

  std::int64_t integer(const Entry& e, std::int64_t lo, std::int64_t hi,
                       const std::string& expected) const {
    const auto x = is_plain(e.value) ? to_integer<std::int64_t>(e.value.Scalar()) : std::nullopt;
    if (!x || *x < lo || *x > hi) fail(e.loc, expected, render(e.value));
    return *x;
  }

  std::uint64_t unsigned_integer(const Entry& e) const {
    const auto x = is_plain(e.value) ? to_integer<std::uint64_t>(e.value.Scalar()) : std::nullopt;
    if (!x) fail(e.loc, "a non-negative integer", render(e.value));
    return *x;
  }

  bool boolean(const Entry& e) const {
    if (is_plain(e.value)) {
      const std::string& s = e.value.Scalar();
      if (s == "true" || s == "True" || s == "TRUE") return true;
      if (s == "false" || s == "False" || s == "FALSE") return false;
    }
    fail(e.loc, "true or false", render(e.value));
  }

  std::string text(const Entry& e, bool may_be_empty) const {
    if (may_be_empty && e.value.IsNull()) return {};
    if (!e.value.IsScalar() || (!may_be_empty && e.value.Scalar().empty())) {
      fail(e.loc, may_be_empty ? "a string" : "a non-empty string", render(e.value));
    }
    if (e.value.Scalar().size() > limits::kMaxText) {
      fail(e.loc, "a string of at most " + std::to_string(limits::kMaxText) + " bytes",
           std::to_string(e.value.Scalar().size()) + " bytes");
    }
    return e.value.Scalar();
  }

  // A sequence of at most `most` entries (limits.hpp); `noun` names them in the message.
  void require_at_most(const Entry& e, std::size_t most, const char* noun) const {
    if (e.value.IsSequence() && e.value.size() > most) {
      fail(e.loc, "at most " + std::to_string(most) + " " + noun,
           std::to_string(e.value.size()) + " " + noun);
    }
  }

  MotionKind motion_choice(const Entry& e) const {
    const std::optional<MotionKind> v =
        e.value.IsScalar() ? parse_enum<MotionKind>(e.value.Scalar()) : std::nullopt;
    if (!v || std::find(kMotionChoices.begin(), kMotionChoices.end(), *v) == kMotionChoices.end()) {
      fail(e.loc, motion_choices(), render(e.value));
    }
    return *v;
  }

  // One of an enumeration's names (its table in the model: enum_table.hpp).
  template <typename E>
  E choice(const Entry& e) const {
    std::optional<E> v;
    if (e.value.IsScalar()) v = parse_enum<E>(e.value.Scalar());
    if (!v) fail(e.loc, enum_choices<E>(), render(e.value));
    return *v;
  }

  Vec2 point(const YAML::Node& n, const Loc& at) const {
    const char* expected = "a point [x, y] of two finite numbers (m)";
    if (!n.IsSequence() || n.size() != 2) fail(at, expected, render(n));
    Vec2 q;
    for (int k = 0; k < 2; ++k) {
      const YAML::Node c = n[static_cast<std::size_t>(k)];
      const std::optional<double> v = is_plain(c) ? to_double(c.Scalar()) : std::nullopt;
      if (!v.has_value() || !std::isfinite(*v)) fail(at, expected, render(n));
      q[k] = *v;
    }
    return q;
  }

  UavId id(const Entry& e) const {
    return static_cast<UavId>(
        integer(e, 1, std::numeric_limits<std::int32_t>::max(), "a positive integer id"));
  }

  // ---- sections ----

  RegionSpec read_region(const Entry& e) {
    RegionSpec r;
    read_map(e.value, e.loc,
             {{"width", [&](const Entry& f) { r.width = number(f, kRegionSize, "m"); }},
              {"height", [&](const Entry& f) { r.height = number(f, kRegionSize, "m"); }}});
    return r;
  }

  // The kind decides which other keys exist, so it is read before the rest.
  static std::optional<Entry> find_kind(const Entry& e) {
    if (!e.value.IsMap()) return std::nullopt;
    for (auto it = e.value.begin(); it != e.value.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == "kind") {
        return Entry{"kind", it->second, child(e.loc, "kind", line_of(it->first))};
      }
    }
    return std::nullopt;
  }

  TerrainSpec read_terrain(const Entry& e) {
    TerrainSpec t;
    if (const auto kind = find_kind(e)) t.kind = choice<TerrainKind>(*kind);
    std::vector<Field> fields = {
        {"kind", [](const Entry&) {}},
        {"z_safe", [&](const Entry& f) { t.z_safe = number(f, kHeight, "m"); }},
    };
    const auto resolution = [&](const Entry& f) {
      t.resolution = number(f, kRegionSize, "m");
      where_.resolution = f.loc;
    };
    if (t.kind == TerrainKind::procedural) {
      fields.push_back({"seed", [&](const Entry& f) { t.seed = unsigned_integer(f); }});
      fields.push_back({"hills", [&](const Entry& f) {
                          t.hills = static_cast<int>(integer(
                              f, 0, limits::kMaxHills,
                              "an integer in [0, " + std::to_string(limits::kMaxHills) + "]"));
                          where_.hills = f.loc;
                        }});
      fields.push_back(
          {"max_height", [&](const Entry& f) { t.max_height = number(f, kHeight, "m"); }});
      fields.push_back(
          {"hill_radius", [&](const Entry& f) { t.hill_radius = number(f, kPositive, "m"); }});
      fields.push_back({"ridges", [&](const Entry& f) {
                          t.ridges = static_cast<int>(integer(
                              f, 0, limits::kMaxRidges,
                              "an integer in [0, " + std::to_string(limits::kMaxRidges) + "]"));
                        }});
      fields.push_back({"resolution", resolution});
    } else if (t.kind == TerrainKind::grid_file) {
      fields.push_back({"file", [&](const Entry& f) { t.file = resolve_relative(text(f, false)); },
                        "a file name (.asc or GeoTIFF) for terrain kind grid (required)"});
      fields.push_back(
          {"height_scale", [&](const Entry& f) { t.height_scale = number(f, kAnyNumber, ""); }});
      fields.push_back(
          {"height_offset", [&](const Entry& f) { t.height_offset = number(f, kSignedHeight, "m"); }});
      // Accepted so one terrain block can switch kinds; a grid keeps its file's cell size.
      fields.push_back({"resolution", resolution});
    }
    read_map(e.value, e.loc, fields, child(e.loc, "kind", 0).path);
    return t;
  }

  std::string resolve_relative(const std::string& file) const {
    const std::filesystem::path p(file);
    if (p.is_absolute()) return file;
    const std::filesystem::path folder = std::filesystem::path(file_).parent_path();
    if (folder.empty()) return file;
    return (folder / p).lexically_normal().string();
  }

  CameraSpec read_camera(const Entry& e) {
    CameraSpec c;
    read_map(
        e.value, e.loc,
        {{"altitude", [&](const Entry& f) { c.altitude = number(f, kAltitude, "m"); }},
         {"fov_deg", [&](const Entry& f) {
            c.fov = deg_to_rad(number(f, kFovDeg, "degrees"));
            where_.fov = f.loc;
          }}});
    return c;
  }

  UavLimits read_uav_limits(const Entry& e) {
    UavLimits u;
    read_map(e.value, e.loc,
             {{"vmax", [&](const Entry& f) { u.vmax = number(f, kSpeedLimit, "m/s"); }},
              {"umax", [&](const Entry& f) { u.umax = number(f, kPositive, "rad/s"); }},
              {"d_safe", [&](const Entry& f) { u.d_safe = number(f, kDistance, "m"); }},
              {"avoidance", [&](const Entry& f) {
                 u.avoidance = choice<AvoidanceMode>(f);
               }}});
    return u;
  }

  UncertaintySpec read_uncertainty(const Entry& e) const {
    UncertaintySpec u;
    read_map(
        e.value, e.loc,
        {{"shape", [&](const Entry& f) { u.shape = choice<BetaShape>(f); }},
         {"hold", [&](const Entry& f) { u.hold = number(f, kNonNegative, "s"); }},
         {"rate", [&](const Entry& f) { u.rate = number(f, kPositive, "1/s"); }}});
    return u;
  }

  EstimationSpec read_estimation(const Entry& e) {
    EstimationSpec x;
    where_.estimation_paths_known = absent(e.loc, "paths_known");
    read_map(
        e.value, e.loc,
        {{"speed_error", [&](const Entry& f) { x.speed_error = number(f, kNonNegative, "m/s"); }},
         {"position_error",
          [&](const Entry& f) { x.position_error = number(f, kNonNegative, "m"); }},
         {"paths_known", [&](const Entry& f) {
            x.paths_known = boolean(f);
            where_.estimation_paths_known = f.loc;
          }},
         {"initial", [&](const Entry& f) {
            x.initial = choice<InitialBelief>(f);
          }},
         {"search", [&](const Entry& f) { x.search = choice<SearchMode>(f); }},
         {"help_age", [&](const Entry& f) { x.help_age = number(f, kNonNegative, "s, 0 = no bound"); }}});
    return x;
  }

  CoveragePathSpec read_coverage(const Entry& e) {
    CoveragePathSpec c;
    read_map(
        e.value, e.loc,
        {{"lane_spacing",
          [&](const Entry& f) {
            c.lane_spacing = number(f, kDistance, "m, 0 = automatic");
            where_.lane_spacing = f.loc;
          }},
         {"margin",
          [&](const Entry& f) { c.margin = number(f, kDistance, "m, 0 = automatic"); }}});
    return c;
  }

  OutputSpec read_output(const Entry& e) {
    OutputSpec o;
    where_.trajectory_period = absent(e.loc, "trajectory_period");
    read_map(e.value, e.loc, {{"trajectory_period", [&](const Entry& f) {
                                 o.trajectory_period = number(f, kNonNegative, "s, 0 = every tick");
                                 where_.trajectory_period = f.loc;
                               }}});
    return o;
  }

  CommSpec read_comm(const Entry& e) const {
    CommSpec c;
    c.enabled = true;
    read_map(
        e.value, e.loc,
        {{"loss", [&](const Entry& f) { c.loss = number(f, kProbability, "probability"); }},
         {"burst", [&](const Entry& f) { c.burst = read_burst(f); }},
         {"range", [&](const Entry& f) { c.range = read_range(f); }},
         {"latency", [&](const Entry& f) { c.latency = read_latency(f); }},
         {"max_age", [&](const Entry& f) { c.max_age = number(f, kPositive, "s"); }},
         {"dead_reckoning", [&](const Entry& f) { c.dead_reckoning = boolean(f); }},
         {"radio", [&](const Entry& f) { c.radio = choice<RadioDelivery>(f); }}});
    return c;
  }

  BurstSpec read_burst(const Entry& e) const {
    BurstSpec b;
    Loc length_at = absent(e.loc, "mean_length");
    Loc fraction_at = absent(e.loc, "bad_fraction");
    read_map(e.value, e.loc,
             {{"mean_length",
               [&](const Entry& f) {
                 b.mean_length = number(f, kNonNegative, "ticks, 0 = no bursts");
                 length_at = f.loc;
               }},
              {"bad_fraction",
               [&](const Entry& f) {
                 b.bad_fraction = number(f, kFraction, "fraction of ticks");
                 fraction_at = f.loc;
               }},
              {"loss_good", [&](const Entry& f) { b.loss_good = number(f, kProbability, "probability"); }},
              {"loss_bad", [&](const Entry& f) { b.loss_bad = number(f, kProbability, "probability"); }}});
    if (b.mean_length > 0.0 && b.mean_length < 1.0) {
      fail(length_at, "0 (no bursts) or at least 1 tick: a bad spell lasts one tick or more",
           num(b.mean_length));
    }
    if (b.bad_fraction > 0.0 && b.mean_length == 0.0) {
      fail(length_at, "a mean bad-spell length of at least 1 tick, since bad_fraction is " +
                          num(b.bad_fraction),
           num(b.mean_length), {fraction_at.path});
    }
    // P(good -> bad) = f / (L (1 - f)) must be a probability.
    if (b.mean_length >= 1.0 && b.bad_fraction > b.mean_length / (1.0 + b.mean_length)) {
      fail(fraction_at,
           "at most L / (1 + L) = " + num(b.mean_length / (1.0 + b.mean_length)) +
               " for mean_length L = " + num(b.mean_length) + " (a longer spell allows more)",
           num(b.bad_fraction), {length_at.path});
    }
    return b;
  }

  RangeSpec read_range(const Entry& e) const {
    RangeSpec r;
    if (const auto kind = find_kind(e)) r.kind = choice<RangeKind>(*kind);
    std::vector<Field> fields = {{"kind", [](const Entry&) {}, "kind: none, disk or log_distance (required)"}};
    if (r.kind == RangeKind::disk) {
      fields.push_back({"radius", [&](const Entry& f) { r.radius = number(f, kPositive, "m"); },
                        "a radius in m for range kind disk (required)"});
    } else if (r.kind == RangeKind::log_distance) {
      fields.push_back({"tx_power_dbm", [&](const Entry& f) { r.tx_power_dbm = number(f, kAnyNumber, "dBm"); }});
      fields.push_back({"reference_loss_db",
                        [&](const Entry& f) { r.reference_loss_db = number(f, kNonNegative, "dB at 1 m"); }});
      fields.push_back({"exponent", [&](const Entry& f) { r.exponent = number(f, kPositive, ""); }});
      fields.push_back(
          {"shadowing_db", [&](const Entry& f) { r.shadowing_db = number(f, kNonNegative, "dB"); }});
      fields.push_back(
          {"threshold_dbm", [&](const Entry& f) { r.threshold_dbm = number(f, kAnyNumber, "dBm"); }});
    }
    read_map(e.value, e.loc, fields, child(e.loc, "kind", 0).path);
    return r;
  }

  LatencySpec read_latency(const Entry& e) const {
    LatencySpec l;
    const auto ticks = [&](const Entry& f) {
      return static_cast<int>(integer(f, 0, 1000, "a whole number of ticks in [0, 1000]"));
    };
    read_map(e.value, e.loc,
             {{"fixed_ticks", [&](const Entry& f) { l.fixed_ticks = ticks(f); }},
              {"jitter_ticks", [&](const Entry& f) { l.jitter_ticks = ticks(f); }}});
    return l;
  }

  void require_sequence(const Entry& e, const char* expected) const {
    if (!e.value.IsSequence() || e.value.size() == 0) fail(e.loc, expected, render(e.value));
  }

  // Ids must be unique within their list: a second use names the first.
  void check_unique(std::map<std::int32_t, std::string>& used, std::int32_t id, const Loc& at,
                    const char* noun) const {
    const auto [it, fresh] = used.emplace(id, at.path.substr(0, at.path.rfind('.')));
    if (!fresh) {
      fail(at,
           std::string("an id not used by another ") + noun + " (" + it->second + " has id " +
               std::to_string(id) + ")",
           std::to_string(id));
    }
  }

  std::vector<UavSpec> read_team(const Entry& e) {
    require_sequence(e, "a non-empty sequence of UAVs, each {id, position, heading_deg}");
    require_at_most(e, limits::kMaxTeam, "UAVs");
    where_.team = e.loc;
    std::vector<UavSpec> team;
    std::map<std::int32_t, std::string> used;
    for (std::size_t i = 0; i < e.value.size(); ++i) {
      const YAML::Node n = e.value[i];
      const Loc at = element(e.loc, i, n);
      UavSpec u;
      Loc pos_loc;
      read_map(n, at,
               {{"id",
                 [&](const Entry& f) {
                   u.id = id(f);
                   check_unique(used, u.id, f.loc, "UAV");
                 },
                 "a positive integer id (required)"},
                {"position",
                 [&](const Entry& f) {
                   u.position = point(f.value, f.loc);
                   pos_loc = f.loc;
                 },
                 "a point [x, y] of two finite numbers (m) (required)"},
                {"heading_deg", [&](const Entry& f) {
                   u.heading = deg_to_rad(number(f, kHeadingDeg, "degrees"));
                 }}});
      team.push_back(u);
      where_.uav_position.push_back(pos_loc);
    }
    return team;
  }

  std::vector<TargetSpec> read_targets(const Entry& e) {
    require_sequence(e, "a non-empty sequence of targets, each {id, path, speed, ...}");
    require_at_most(e, limits::kMaxTargets, "targets");
    where_.targets_list = e.loc;
    std::vector<TargetSpec> targets;
    std::map<std::int32_t, std::string> used;
    for (std::size_t i = 0; i < e.value.size(); ++i) {
      const YAML::Node n = e.value[i];
      const Loc at = element(e.loc, i, n);
      TargetSpec t;
      TargetWhere w;
      bool has_path = false;
      w.speed = absent(at, "speed");
      read_map(n, at,
               {{"id",
                 [&](const Entry& f) {
                   t.id = id(f);
                   check_unique(used, t.id, f.loc, "target");
                 },
                 "a positive integer id (required)"},
                {"speed",
                 [&](const Entry& f) {
                   t.speed = number(f, kNonNegative, "m/s");
                   w.speed = f.loc;
                 }},
                {"phase",
                 [&](const Entry& f) { t.phase = number(f, kFraction, "fraction of the period"); }},
                {"speed_variation",
                 [&](const Entry& f) { t.speed_variation = number(f, kFraction, "fraction"); }},
                {"path",
                 [&](const Entry& f) {
                   t.path = read_path(f, w);
                   has_path = true;
                 }},
                {"motion", [&](const Entry& f) { t.motion = read_motion(f, w); }}});
      // A target moves either on a fixed path or by a motion model, never both.
      if (t.motion.kind == MotionKind::path && !has_path) {
        fail(child(at, "path", at.line), "a path map {kind, ...} (required)", "");
      }
      if (t.motion.kind != MotionKind::path && has_path) {
        fail(w.path, std::string("no path for a target with motion kind ") + to_string(t.motion.kind),
             "a path", {w.motion.path});
      }
      targets.push_back(t);
      where_.targets.push_back(w);
    }
    return targets;
  }

  MotionSpec read_motion(const Entry& e, TargetWhere& w) const {
    MotionSpec m;
    w.motion = e.loc;
    if (!e.value.IsMap()) {
      fail(e.loc, "a motion map {kind: random_walk, ...} or {kind: roads, start_node}",
           render(e.value));
    }
    const auto kind = find_kind(e);
    if (!kind) fail(child(e.loc, "kind", e.loc.line), motion_choices() + " (required)", "");
    m.kind = motion_choice(*kind);
    std::vector<Field> fields = {{"kind", [](const Entry&) {}, nullptr}};
    if (m.kind == MotionKind::random_walk) {
      fields.push_back({"start",
                        [&](const Entry& f) {
                          m.start = point(f.value, f.loc);
                          w.start = f.loc;
                        },
                        "a point [x, y] of two finite numbers (m) (required)"});
      w.speed_max = absent(e.loc, "speed_max");
      fields.push_back({"speed_max", [&](const Entry& f) {
                          m.speed_max = number(f, kPositive, "m/s");
                          w.speed_max = f.loc;
                        }});
      fields.push_back(
          {"turn_sigma", [&](const Entry& f) { m.turn_sigma = number(f, kNonNegative, "rad"); }});
      fields.push_back(
          {"leg_time", [&](const Entry& f) { m.leg_time = number(f, kPositive, "s"); }});
    } else {
      fields.push_back({"start_node",
                        [&](const Entry& f) {
                          m.start_node = static_cast<int>(integer(
                              f, 0, std::numeric_limits<int>::max(), "a node index (from 0)"));
                          w.start_node = f.loc;
                        },
                        "a node index of roads.nodes, from 0 (required)"});
    }
    read_map(e.value, e.loc, fields, child(e.loc, "kind", 0).path);
    return m;
  }

  RoadNetwork read_roads(const Entry& e) {
    RoadNetwork r;
    where_.roads = e.loc;
    read_map(
        e.value, e.loc,
        {{"nodes",
          [&](const Entry& f) {
            require_sequence(f, "a non-empty sequence of points [[x, y], ...]");
            require_at_most(f, limits::kMaxRoadNodes, "nodes");
            for (std::size_t k = 0; k < f.value.size(); ++k) {
              const Loc at = element(f.loc, k, f.value[k]);
              r.nodes.push_back(point(f.value[k], at));
              where_.road_nodes.push_back(at);
            }
          },
          "a non-empty sequence of points [[x, y], ...] (required)"},
         {"edges",
          [&](const Entry& f) {
            const char* expected = "a pair of node indices [a, b] (from 0)";
            require_sequence(f, "a non-empty sequence of node index pairs [[a, b], ...]");
            require_at_most(f, limits::kMaxRoadEdges, "edges");
            for (std::size_t k = 0; k < f.value.size(); ++k) {
              const YAML::Node n = f.value[k];
              const Loc at = element(f.loc, k, n);
              if (!n.IsSequence() || n.size() != 2) fail(at, expected, render(n));
              int ends[2] = {0, 0};
              for (std::size_t c = 0; c < 2; ++c) {
                const YAML::Node v = n[c];
                const auto x = is_plain(v) ? to_integer<std::int64_t>(v.Scalar()) : std::nullopt;
                if (!x || *x < 0 || *x > std::numeric_limits<int>::max()) fail(at, expected, render(n));
                ends[c] = static_cast<int>(*x);
              }
              r.edges.emplace_back(ends[0], ends[1]);
              where_.road_edges.push_back(at);
            }
          },
          "a non-empty sequence of node index pairs [[a, b], ...] (required)"}});
    return r;
  }

  PathSpec read_path(const Entry& e, TargetWhere& w) const {
    PathSpec p;
    w.path = e.loc;
    std::vector<Field> fields = {{"kind", [](const Entry&) {}, nullptr}};
    if (e.value.IsDefined() && !e.value.IsNull() && !e.value.IsMap()) {
      fail(e.loc, "a path map {kind, points} or {kind: circle, center, radius, clockwise}",
           render(e.value));
    }
    if (const auto kind = find_kind(e)) {
      p.kind = choice<PathKind>(*kind);
    } else if (e.value.IsMap() || e.value.IsNull()) {
      fail(child(e.loc, "kind", e.loc.line), enum_choices<PathKind>() + " (required)", "");
    }
    if (p.kind == PathKind::circle) {
      fields.push_back({"center",
                        [&](const Entry& f) {
                          p.center = point(f.value, f.loc);
                          w.center = f.loc;
                        },
                        "a point [x, y] of two finite numbers (m) (required)"});
      fields.push_back({"radius",
                        [&](const Entry& f) {
                          p.radius = number(f, kPositive, "m");
                          w.radius = f.loc;
                        },
                        "a positive number (m) (required)"});
      fields.push_back({"clockwise", [&](const Entry& f) { p.clockwise = boolean(f); }});
    } else {
      fields.push_back({"points", [&](const Entry& f) { read_points(f, p, w); },
                        "a sequence of points [[x, y], ...] (required)"});
    }
    read_map(e.value, e.loc, fields, child(e.loc, "kind", 0).path);
    return p;
  }

  void read_points(const Entry& e, PathSpec& p, TargetWhere& w) const {
    const std::size_t need = p.kind == PathKind::loop ? 3 : 2;
    const std::string expected = "at least " + std::to_string(need) +
                                 " points [[x, y], ...] for a " + to_string(p.kind) + " path";
    if (!e.value.IsSequence()) fail(e.loc, expected, render(e.value));
    require_at_most(e, limits::kMaxPathPoints, "points");
    for (std::size_t k = 0; k < e.value.size(); ++k) {
      const YAML::Node n = e.value[k];
      const Loc at = element(e.loc, k, n);
      const Vec2 q = point(n, at);
      if (!p.points.empty() && q == p.points.back()) {
        fail(at,
             "a point different from the previous one (identical consecutive points make a "
             "zero-length segment)",
             point_text(q));
      }
      p.points.push_back(q);
      w.points.push_back(at);
    }
    if (p.points.size() < need) {
      const std::size_t got = p.points.size();
      fail(e.loc, expected, std::to_string(got) + (got == 1 ? " point" : " points"));
    }
    if (p.kind == PathKind::loop && p.points.front() == p.points.back()) {
      fail(w.points.back(),
           "a point different from the first one (a loop closes itself: do not repeat the first "
           "point)",
           point_text(p.points.back()));
    }
  }

  // ---- checks that involve more than one section ----

  void check_across(const Scenario& s) const {
    // dt against duration. The sweep tool may change either, so both are related.
    if (s.dt > s.duration) {
      fail(where_.dt, "a time step no longer than duration (" + num(s.duration) + " s)",
           found_number(s.dt, where_.dt), {"duration"});
    }
    const double ratio = s.duration / s.dt;
    if (ratio > static_cast<double>(limits::kMaxTicks)) {
      fail(where_.dt,
           "at most " + std::to_string(limits::kMaxTicks) + " ticks (duration / dt)",
           num(ratio) + " ticks of " + num(s.dt) + " s", {"duration"});
    }
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      fail(where_.dt,
           "a time step that divides duration (" + num(s.duration) +
               " s) into a whole number of ticks",
           found_number(s.dt, where_.dt), {"duration"});
    }
    check_sizes(s, std::llround(ratio));

    if (s.algorithm == Algorithm::single_uav && s.uavs.size() != 1) {
      fail(where_.team, "exactly one UAV for algorithm single",
           std::to_string(s.uavs.size()) + " UAVs", {"algorithm"});
    }
    // team is required to be non-empty, which covers coverage_path's need for one UAV; the
    // check stays so that the rule is written down where the rules are.
    if (s.algorithm == Algorithm::coverage_path && s.uavs.empty()) {
      fail(where_.team, "at least one UAV for algorithm coverage_path", "0 UAVs", {"algorithm"});
    }

    check_roads(s);
    const std::string region =
        "the region [0, " + num(s.region.width) + "] x [0, " + num(s.region.height) + "] m";
    const auto in_region = [&](const Vec2& q) {
      return q.x() >= 0.0 && q.x() <= s.region.width && q.y() >= 0.0 && q.y() <= s.region.height;
    };
    for (std::size_t i = 0; i < s.uavs.size(); ++i) {
      if (!in_region(s.uavs[i].position)) {
        fail(where_.uav_position[i], "a point inside " + region, point_text(s.uavs[i].position),
             {"region"});
      }
    }
    for (std::size_t j = 0; j < s.targets.size(); ++j) {
      const TargetSpec& t = s.targets[j];
      const TargetWhere& w = where_.targets[j];
      if (t.speed >= s.uav.vmax) {
        fail(w.speed, "a speed below uav.vmax (" + num(s.uav.vmax) + " m/s)",
             found_number(t.speed, w.speed), {"uav.vmax"});
      }
      if (t.motion.kind != MotionKind::path) {
        // The UAVs cannot know a path that is drawn as the target goes.
        if (s.estimation.paths_known) {
          fail(where_.estimation_paths_known,
               std::string("false: target ") + std::to_string(t.id) + " moves by " +
                   to_string(t.motion.kind) + ", not on a path the UAVs could know",
               "true", {w.motion.path});
        }
        if (t.motion.kind == MotionKind::random_walk) {
          if (!in_region(t.motion.start)) {
            fail(w.start, "a point inside " + region, point_text(t.motion.start), {"region"});
          }
          if (t.motion.speed_max >= s.uav.vmax) {
            fail(w.speed_max, "a speed below uav.vmax (" + num(s.uav.vmax) + " m/s)",
                 found_number(t.motion.speed_max, w.speed_max), {"uav.vmax"});
          }
        } else {
          const auto nodes = static_cast<int>(s.roads.nodes.size());
          if (t.motion.start_node >= nodes) {
            fail(w.start_node,
                 nodes == 0 ? std::string("a top-level roads: {nodes, edges} map for a roads target")
                            : "a node index below " + std::to_string(nodes) + " (roads.nodes)",
                 std::to_string(t.motion.start_node), {"roads"});
          }
          const bool has_edge = std::any_of(s.roads.edges.begin(), s.roads.edges.end(), [&](const auto& e) {
            return e.first == t.motion.start_node || e.second == t.motion.start_node;
          });
          if (!has_edge) {
            fail(w.start_node, "a node with at least one road (roads.edges)",
                 std::to_string(t.motion.start_node), {"roads"});
          }
        }
        continue;
      }
      if (t.path.kind == PathKind::circle) {
        const Vec2& c = t.path.center;
        const double r = t.path.radius;
        if (c.x() - r < 0.0 || c.x() + r > s.region.width || c.y() - r < 0.0 ||
            c.y() + r > s.region.height) {
          fail(w.path, "a circle that lies inside " + region,
               "center " + point_text(c) + ", radius " + num(r),
               {"region", w.center.path, w.radius.path});
        }
      } else {
        for (std::size_t k = 0; k < t.path.points.size(); ++k) {
          if (!in_region(t.path.points[k])) {
            fail(w.points[k], "a point inside " + region, point_text(t.path.points[k]), {"region"});
          }
        }
      }
    }
  }

  // What the mission makes the processes allocate and compute, beyond each key's own bound.
  void check_sizes(const Scenario& s, std::int64_t ticks) const {
    std::size_t points = 0;
    for (const TargetSpec& t : s.targets) points += t.path.points.size();
    if (points > limits::kMaxMissionPathPoints) {
      fail(where_.targets_list,
           "at most " + std::to_string(limits::kMaxMissionPathPoints) +
               " path points over all targets",
           std::to_string(points) + " points");
    }
    // The report keeps a trajectory row per entity and recorded tick.
    const double every = s.output.trajectory_period > 0.0
                             ? std::max(1.0, std::round(s.output.trajectory_period / s.dt))
                             : 1.0;
    const double rows = (static_cast<double>(ticks) / every + 1.0) *
                        static_cast<double>(s.uavs.size() + s.targets.size());
    if (rows > static_cast<double>(limits::kMaxTrajectoryRows)) {
      fail(where_.trajectory_period,
           "a trajectory period that keeps at most " +
               std::to_string(limits::kMaxTrajectoryRows) + " trajectory rows",
           found_number(s.output.trajectory_period, where_.trajectory_period) + " (" +
               num(std::round(rows)) + " rows)",
           {"duration", "dt", "team", "targets"});
    }
    // Lanes of the coverage path and of a search: the region over the footprint's spacing.
    const double span = std::max(s.region.width, s.region.height);
    if (2.0 * footprint_radius(s.camera) * static_cast<double>(limits::kMaxLanes) < span) {
      fail(where_.fov,
           "a footprint of at least 1 / " + std::to_string(limits::kMaxLanes) +
               " of the region (its lanes are counted)",
           found_number(rad_to_deg(s.camera.fov), where_.fov) + " degrees",
           {"camera.altitude", "region"});
    }
    if (s.coverage_path.lane_spacing > 0.0 &&
        s.coverage_path.lane_spacing * static_cast<double>(limits::kMaxLanes) < span) {
      fail(where_.lane_spacing,
           "0 (automatic) or a spacing of at least 1 / " + std::to_string(limits::kMaxLanes) +
               " of the region",
           num(s.coverage_path.lane_spacing), {"region"});
    }
    if (s.terrain.kind == TerrainKind::procedural) {
      const auto nodes_along = [&](double extent) {
        return std::ceil(extent / s.terrain.resolution - 1e-9) + 1.0;
      };
      const double nodes = nodes_along(s.region.width) * nodes_along(s.region.height);
      if (nodes > static_cast<double>(kMaxGridNodes)) {
        fail(where_.resolution,
             "a resolution that makes at most " + std::to_string(kMaxGridNodes) +
                 " grid nodes over the region",
             found_number(s.terrain.resolution, where_.resolution) + " m (" + num(nodes) +
                 " nodes)",
             {"region"});
      }
      const double work = nodes * static_cast<double>(s.terrain.hills + s.terrain.ridges);
      if (work > limits::kMaxTerrainWork) {
        fail(where_.hills,
             "fewer hills and ridges, or a coarser resolution: at most " +
                 num(limits::kMaxTerrainWork) + " node x bump evaluations",
             std::to_string(s.terrain.hills) + " hills and " + std::to_string(s.terrain.ridges) +
                 " ridges over " + num(nodes) + " nodes",
             {"terrain.ridges", "terrain.resolution", "region"});
      }
    }
  }

  void check_roads(const Scenario& s) const {
    const std::string region =
        "the region [0, " + num(s.region.width) + "] x [0, " + num(s.region.height) + "] m";
    for (std::size_t k = 0; k < s.roads.nodes.size(); ++k) {
      const Vec2& q = s.roads.nodes[k];
      if (q.x() < 0.0 || q.x() > s.region.width || q.y() < 0.0 || q.y() > s.region.height) {
        fail(where_.road_nodes[k], "a point inside " + region, point_text(q), {"region"});
      }
    }
    const auto n = static_cast<int>(s.roads.nodes.size());
    for (std::size_t k = 0; k < s.roads.edges.size(); ++k) {
      const auto [a, b] = s.roads.edges[k];
      const std::string found = "[" + std::to_string(a) + ", " + std::to_string(b) + "]";
      if (a >= n || b >= n) {
        fail(where_.road_edges[k], "node indices below " + std::to_string(n) + " (roads.nodes)",
             found);
      }
      if (a == b || s.roads.nodes[static_cast<std::size_t>(a)] == s.roads.nodes[static_cast<std::size_t>(b)]) {
        fail(where_.road_edges[k], "an edge between two different places", found);
      }
    }
  }

  static std::string found_number(double x, const Loc& at) {
    return at.defaulted ? num(x) + " (the default)" : num(x);
  }

  std::string file_;
  std::vector<AppliedOverride> overrides_;
  Where where_;
};

// ---- parsing and overrides -----------------------------------------------------------------

std::string line_text(const std::string& yaml, int zero_based_line) {
  if (zero_based_line < 0) return {};
  std::istringstream in(yaml);
  std::string line;
  for (int i = 0; i <= zero_based_line; ++i) {
    if (!std::getline(in, line)) return {};
  }
  const auto start = line.find_first_not_of(" \t");
  line = start == std::string::npos ? std::string() : line.substr(start);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.size() > kFoundMax) line = line.substr(0, kFoundMax - 3) + "...";
  return line;
}

// Where each document of a stream starts; nothing else. Counting documents this way, and
// stopping at two, replaces YAML::LoadAll, which yaml-cpp 0.7 never returns from on some inputs
// (a lone ",": found by tests/fuzz).
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

YAML::Node parse_document(const std::string& yaml, const std::string& file) {
  std::vector<YAML::Node> docs;
  try {
    std::istringstream in(yaml);
    YAML::Parser parser(in);
    DocumentStarts documents;
    for (int i = 0; i < 2 && parser.HandleNextDocument(documents); ++i) {
    }
    if (documents.starts.size() > 1) {
      const YAML::Mark& second = documents.starts[1];
      if (second.pos == documents.starts[0].pos) {
        // The parser made no progress: what is there is not a document.
        throw ScenarioError(file, second.line + 1, "", "valid YAML (a map of scenario sections)",
                            line_text(yaml, second.line));
      }
      throw ScenarioError(file, second.line + 1, "", "a single YAML document",
                          "a second document after '---'");
    }
    docs.push_back(YAML::Load(yaml));
  } catch (const YAML::ParserException& ex) {
    throw ScenarioError(file, ex.mark.is_null() ? 0 : ex.mark.line + 1, "",
                        "valid YAML (" + ex.msg + ")", line_text(yaml, ex.mark.line));
  }
  YAML::Node root = docs.empty() ? YAML::Node() : docs.front();
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    throw ScenarioError(file, line_of(root), "",
                        "a map of scenario sections (name, team, targets, ...)", render(root));
  }
  if (!root.IsMap()) root.reset(YAML::Node(YAML::NodeType::Map));
  return root;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

// Writes one "a.b.c=value" into the tree and says which paths it wrote.
AppliedOverride apply_override(YAML::Node& root, const std::string& spec, const std::string& file) {
  const auto bad = [&](const std::string& key, const std::string& expected,
                       const std::string& found) {
    return ScenarioError(file, 0, key, expected, found, spec);
  };
  const auto eq = spec.find('=');
  if (eq == std::string::npos) throw bad("", "an override of the form key=value", spec);
  const std::string key = trim(std::string_view(spec).substr(0, eq));
  if (key.empty()) throw bad("", "a key before '=' (like uav.vmax=0.75)", spec);

  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    throw bad("", "a dotted key with no empty parts (like team.1.position)", key);
  }

  YAML::Node value;
  const std::string value_text = spec.substr(eq + 1);
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::ParserException& ex) {
    throw bad(key, "a YAML value after '=' (" + ex.msg + ")", value_text);
  }

  AppliedOverride applied{spec, {}};
  YAML::Node cur;
  cur.reset(root);
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    YAML::Node next;
    if (cur.IsMap()) {
      const std::string sub = path.empty() ? part : path + "." + part;
      if (last) {
        cur[part] = value;
      } else {
        // Missing or empty sections are created, so --set can fill in an optional section.
        const YAML::Node existing = cur[part];
        if (!existing.IsDefined() || existing.IsNull()) {
          cur[part] = YAML::Node(YAML::NodeType::Map);
          if (applied.owned.empty()) applied.owned.push_back(sub);
        }
        next.reset(cur[part]);
      }
      path = sub;
    } else if (cur.IsSequence()) {
      const auto index =
          std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; })
              ? to_integer<std::size_t>(part)
              : std::nullopt;
      if (!index) throw bad(path, "a numeric index into the sequence " + path, part);
      if (*index >= cur.size()) {
        throw bad(path,
                  "an index below " + std::to_string(cur.size()) + " (" + path + " has " +
                      std::to_string(cur.size()) + (cur.size() == 1 ? " entry" : " entries") +
                      ", counted from 0)",
                  part);
      }
      // Only in-range integer subscripts: yaml-cpp turns a sequence into a map otherwise.
      if (last) {
        cur[*index] = value;
      } else {
        next.reset(cur[*index]);
      }
      path += "[" + std::to_string(*index) + "]";  // as validation spells it: 01 is [1]
    } else {
      throw bad(path, "a map or a sequence to set '" + part + "' in", render(cur));
    }
    if (!last) cur.reset(next);
  }
  applied.owned.push_back(path);
  return applied;
}

}  // namespace

Scenario load_scenario_text(const std::string& yaml, const std::string& source_name,
                            const std::vector<std::string>& overrides) {
  YAML::Node root = parse_document(yaml, source_name);
  std::vector<AppliedOverride> applied;
  applied.reserve(overrides.size());
  for (const std::string& spec : overrides) {
    applied.push_back(apply_override(root, spec, source_name));
  }
  Reader reader(source_name, std::move(applied));
  return reader.read(root);
}

Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = read_input_file(path, limits::kMaxScenarioBytes);
  } catch (const std::runtime_error& e) {
    throw ScenarioError(path, 0, "",
                        "a readable regular scenario file of at most " +
                            std::to_string(limits::kMaxScenarioBytes) + " bytes",
                        e.what());
  }
  return load_scenario_text(text, path, overrides);
}

}  // namespace uavcov
