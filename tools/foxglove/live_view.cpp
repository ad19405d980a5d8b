#include "live_view.hpp"

#include "rollout_planner.hpp"
#include "world_sim.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace uavcov::foxglove {

namespace {

using json = nlohmann::json;

// The parts of foxglove.SceneUpdate (https://docs.foxglove.dev/docs/visualization/message-schemas/scene-update)
// that the view fills, as a JSON Schema: the Foxglove app knows the type by its name.
constexpr const char* kSceneSchema = R"json({
  "title": "foxglove.SceneUpdate",
  "type": "object",
  "$defs": {
    "time": {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
    "vector3": {"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}}},
    "quaternion": {"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}, "w": {"type": "number"}}},
    "pose": {"type": "object", "properties": {"position": {"$ref": "#/$defs/vector3"}, "orientation": {"$ref": "#/$defs/quaternion"}}},
    "color": {"type": "object", "properties": {"r": {"type": "number"}, "g": {"type": "number"}, "b": {"type": "number"}, "a": {"type": "number"}}},
    "arrow": {"type": "object", "properties": {"pose": {"$ref": "#/$defs/pose"}, "shaft_length": {"type": "number"}, "shaft_diameter": {"type": "number"}, "head_length": {"type": "number"}, "head_diameter": {"type": "number"}, "color": {"$ref": "#/$defs/color"}}},
    "sphere": {"type": "object", "properties": {"pose": {"$ref": "#/$defs/pose"}, "size": {"$ref": "#/$defs/vector3"}, "color": {"$ref": "#/$defs/color"}}},
    "line": {"type": "object", "properties": {"type": {"type": "integer", "description": "0 line strip, 1 line loop, 2 line list"}, "pose": {"$ref": "#/$defs/pose"}, "thickness": {"type": "number"}, "scale_invariant": {"type": "boolean"}, "points": {"type": "array", "items": {"$ref": "#/$defs/vector3"}}, "color": {"$ref": "#/$defs/color"}, "colors": {"type": "array"}, "indices": {"type": "array"}}},
    "text": {"type": "object", "properties": {"pose": {"$ref": "#/$defs/pose"}, "billboard": {"type": "boolean"}, "font_size": {"type": "number"}, "scale_invariant": {"type": "boolean"}, "color": {"$ref": "#/$defs/color"}, "text": {"type": "string"}}},
    "entity": {"type": "object", "properties": {
      "timestamp": {"$ref": "#/$defs/time"}, "frame_id": {"type": "string"}, "id": {"type": "string"},
      "lifetime": {"$ref": "#/$defs/time"}, "frame_locked": {"type": "boolean"},
      "metadata": {"type": "array", "items": {"type": "object", "properties": {"key": {"type": "string"}, "value": {"type": "string"}}}},
      "arrows": {"type": "array", "items": {"$ref": "#/$defs/arrow"}}, "cubes": {"type": "array"},
      "spheres": {"type": "array", "items": {"$ref": "#/$defs/sphere"}}, "cylinders": {"type": "array"},
      "lines": {"type": "array", "items": {"$ref": "#/$defs/line"}}, "triangles": {"type": "array"},
      "texts": {"type": "array", "items": {"$ref": "#/$defs/text"}}, "models": {"type": "array"}}}
  },
  "properties": {
    "deletions": {"type": "array", "items": {"type": "object", "properties": {"timestamp": {"$ref": "#/$defs/time"}, "type": {"type": "integer", "description": "0 matching id, 1 all"}, "id": {"type": "string"}}}},
    "entities": {"type": "array", "items": {"$ref": "#/$defs/entity"}}
  }
})json";

constexpr const char* kTauSchema = R"json({
  "title": "uavcov.view.Tau",
  "description": "tau of (6) so far: the largest revisit gap of any target, open gaps included",
  "type": "object",
  "properties": {"timestamp": {"type": "object"}, "time_s": {"type": "number"}, "tau_so_far_s": {"type": "number"}}
})json";

constexpr const char* kTargetAgeSchema = R"json({
  "title": "uavcov.view.TargetAge",
  "description": "Per target: seconds since some UAV last covered it (0 while covered)",
  "type": "object",
  "properties": {
    "timestamp": {"type": "object"}, "time_s": {"type": "number"}, "max_age_s": {"type": "number"},
    "targets": {"type": "array", "items": {"type": "object", "properties": {"id": {"type": "integer"}, "age_s": {"type": "number"}, "covered": {"type": "boolean"}}}}
  }
})json";

constexpr const char* kLinksSchema = R"json({
  "title": "uavcov.view.LinkDelivery",
  "description": "The monitor's links: samples received against expected so far, per topic",
  "type": "object",
  "properties": {
    "timestamp": {"type": "object"}, "time_s": {"type": "number"},
    "links": {"type": "array", "items": {"type": "object", "properties": {"topic": {"type": "string"}, "from": {"type": "string"}, "to": {"type": "string"}, "received": {"type": "integer"}, "expected": {"type": "integer"}, "delivery": {"type": "number"}}}}
  }
})json";

constexpr const char* kFrame = "map";
constexpr int kCirclePoints = 48;

std::uint64_t to_ns(double t) { return static_cast<std::uint64_t>(std::llround(std::max(0.0, t) * 1e9)); }

json stamp(std::uint64_t ns) { return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}}; }

json vec3(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

json pose(double x, double y, double z, double yaw = 0.0) {
  return {{"position", vec3(x, y, z)},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}};
}

json color(double r, double g, double b, double a = 1.0) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

// One colour per UAV, by its place in the roster.
json uav_color(std::size_t i, double a = 1.0) {
  static constexpr double kPalette[][3] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},  {0.58, 0.4, 0.74},
                                           {0.09, 0.75, 0.81}, {0.89, 0.47, 0.76}, {0.55, 0.34, 0.29},
                                           {0.74, 0.74, 0.13}, {0.5, 0.5, 0.5}};
  const auto& c = kPalette[i % std::size(kPalette)];
  return color(c[0], c[1], c[2], a);
}

json line(int type, const json& points, const json& c, double thickness = 0.3) {
  return {{"type", type},           {"pose", pose(0, 0, 0)},    {"thickness", thickness},
          {"scale_invariant", false}, {"points", points},         {"color", c},
          {"colors", json::array()},  {"indices", json::array()}};
}

json text(double x, double y, double z, const std::string& s) {
  return {{"pose", pose(x, y, z)}, {"billboard", true}, {"font_size", 14.0},
          {"scale_invariant", true}, {"color", color(1, 1, 1)}, {"text", s}};
}

json entity(const std::string& id, std::uint64_t ns) {
  json e = {{"timestamp", stamp(ns)}, {"frame_id", kFrame}, {"id", id},
            {"lifetime", stamp(0)},   {"frame_locked", false}, {"metadata", json::array()}};
  for (const char* k : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    e[k] = json::array();
  }
  return e;
}

// Who sends each topic the monitor reads.
std::string sender_of(const std::string& topic) {
  if (topic.rfind("uav_state/uav", 0) == 0) return "uav " + topic.substr(13);
  if (topic == "uav_state" || topic == "team_belief") return "uavs";
  return "world";
}

// The rollout planner's partition, played from ground truth: the row of `uavs` owning each
// target (as rollout_planner.hpp's balanced_partition).
std::vector<int> rollout_owners(const Scenario& s, const std::vector<UavState>& uavs,
                                const std::vector<TargetTruth>& truth,
                                const std::map<TargetId, double>& last_covered,
                                const std::map<TargetId, bool>& covered, double time) {
  RolloutProblem p;
  p.self = uavs.front().uav;
  p.time = time;
  p.limits = rollout_limits(s, s.uav.vmax, s.uav.umax);
  for (const UavState& u : uavs) p.uavs.push_back({u.uav, u.position, u.heading, u.pursuit});
  for (const TargetTruth& t : truth) {
    RolloutTarget r;
    r.id = t.target;
    r.last_seen = last_covered.at(t.target);
    r.eligible = !covered.at(t.target);
    const Vec2 at = t.position.head<2>();
    const Vec2 v = t.velocity;
    r.predict = [at, v, time](double when) { return Vec2(at + v * (when - time)); };
    p.targets.push_back(std::move(r));
  }
  return balanced_partition(p);
}

}  // namespace

std::vector<ChannelSpec> view_channels() {
  return {{kSceneChannel, "uavcov/view/scene", "json", "foxglove.SceneUpdate", kSceneSchema, "jsonschema"},
          {kTauChannel, "uavcov/view/tau", "json", "uavcov.view.Tau", kTauSchema, "jsonschema"},
          {kTargetAgeChannel, "uavcov/view/target_age", "json", "uavcov.view.TargetAge",
           kTargetAgeSchema, "jsonschema"},
          {kLinksChannel, "uavcov/view/links", "json", "uavcov.view.LinkDelivery", kLinksSchema,
           "jsonschema"}};
}

std::vector<Vec2> voronoi_cell(const std::vector<Vec2>& sites, std::size_t i, double width,
                               double height) {
  std::vector<Vec2> cell = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  const Vec2& a = sites.at(i);
  for (std::size_t j = 0; j < sites.size() && !cell.empty(); ++j) {
    const Vec2& b = sites[j];
    if (j == i || b == a) continue;
    // Keep |p - a| <= |p - b|, that is (b - a).p <= (|b|^2 - |a|^2) / 2 (Sutherland-Hodgman).
    const Vec2 n = b - a;
    const double limit = (b.squaredNorm() - a.squaredNorm()) / 2;
    const auto inside = [&](const Vec2& p) { return n.dot(p) <= limit; };
    std::vector<Vec2> kept;
    for (std::size_t k = 0; k < cell.size(); ++k) {
      const Vec2& p = cell[k];
      const Vec2& q = cell[(k + 1) % cell.size()];
      if (inside(p)) kept.push_back(p);
      if (inside(p) != inside(q)) {
        const double s = (limit - n.dot(p)) / n.dot(q - p);
        kept.push_back(p + s * (q - p));
      }
    }
    cell = std::move(kept);
  }
  return cell;
}

LiveView::LiveView(Publisher& out, LiveViewOptions options) : out_(out), options_(options) {}

void LiveView::on_tick(const nodes::MonitorTick& tick) {
  const Scenario& s = tick.mission.mission.scenario;
  const double time = s.time_of(tick.clock.tick);
  if (tick.mission.mission_id != mission_id_) {  // a new mission: its targets start fresh
    mission_id_ = tick.mission.mission_id;
    last_covered_.clear();
    covered_.clear();
    for (const TargetTruth& t : tick.truth.targets) last_covered_[t.target] = time;
  }
  std::vector<UavPosition> positions;
  for (const UavState& u : tick.clock.states) positions.push_back({u.uav, u.position});
  const TickCoverage coverage =
      compute_coverage(s.camera, *tick.terrain.terrain, tick.truth.targets, positions);
  for (std::size_t j = 0; j < tick.truth.targets.size(); ++j) {
    const TargetId id = tick.truth.targets[j].target;
    const bool seen = !coverage.seen_by[j].empty();
    covered_[id] = seen;
    if (seen || last_covered_.count(id) == 0) last_covered_[id] = time;
  }
  const auto now = std::chrono::steady_clock::now();
  const bool due = updates_ == 0 || tick.clock.finished ||
                   std::chrono::duration<double>(now - last_update_).count() >= options_.min_interval_s;
  if (!due) return;
  last_update_ = now;
  ++updates_;
  publish(tick, time);
}

void LiveView::publish(const nodes::MonitorTick& tick, double time) {
  const Scenario& s = tick.mission.mission.scenario;
  const Terrain& terrain = *tick.terrain.terrain;
  const std::uint64_t ns = to_ns(time);
  const double half_fov = std::tan(s.camera.fov / 2);
  const auto& states = tick.clock.states;

  json entities = json::array();
  {
    json region = entity("region", ns);
    const double w = s.region.width, h = s.region.height;
    region["lines"].push_back(line(1, {vec3(0, 0, 0), vec3(w, 0, 0), vec3(w, h, 0), vec3(0, h, 0)},
                                   color(0.8, 0.8, 0.8), 0.2));
    entities.push_back(std::move(region));
  }
  std::map<TargetId, const TargetTruth*> targets;
  for (const TargetTruth& t : tick.truth.targets) targets[t.target] = &t;

  std::vector<Vec2> sites;
  for (const UavState& u : states) sites.push_back(u.position);
  std::vector<int> owners;  // rollout: the UAV row owning each target
  if (s.algorithm == Algorithm::rollout && !states.empty() && !tick.truth.targets.empty()) {
    owners = rollout_owners(s, states, tick.truth.targets, last_covered_, covered_, time);
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    const UavState& u = states[i];
    const std::size_t roster = static_cast<std::size_t>(
        std::find_if(s.uavs.begin(), s.uavs.end(), [&](const UavSpec& x) { return x.id == u.uav; }) -
        s.uavs.begin());
    const std::string id = std::to_string(u.uav);
    const double x = u.position.x(), y = u.position.y(), z = s.camera.altitude;
    json e = entity("uav/" + id, ns);
    e["metadata"] = {{{"key", "mode"}, {"value", to_string(u.mode)}},
                     {{"key", "pursuit"}, {"value", std::to_string(u.pursuit)}}};
    e["arrows"].push_back({{"pose", pose(x, y, z, std::atan2(u.heading.y(), u.heading.x()))},
                           {"shaft_length", 3.0}, {"shaft_diameter", 0.6},
                           {"head_length", 1.5}, {"head_diameter", 1.5},
                           {"color", uav_color(roster)}});
    e["texts"].push_back(text(x, y, z + 2.5,
                              "UAV " + id + (u.pursuit != 0 ? " > " + std::to_string(u.pursuit) : "")));
    // The footprint on the ground under the UAV: radius (Z - h) tan(alpha / 2).
    const double ground = terrain.height(u.position);
    const double r = (z - ground) * half_fov;
    json circle = json::array();
    for (int k = 0; k < kCirclePoints; ++k) {
      const double a = 2 * kPi * k / kCirclePoints;
      circle.push_back(vec3(x + r * std::cos(a), y + r * std::sin(a), ground + 0.05));
    }
    e["lines"].push_back(line(1, circle, uav_color(roster), 0.3));
    const auto pursued = targets.find(u.pursuit);
    if (pursued != targets.end()) {
      const Vec3& p = pursued->second->position;
      e["lines"].push_back(line(0, {vec3(x, y, z), vec3(p.x(), p.y(), p.z())}, uav_color(roster, 0.6), 0.15));
    }
    entities.push_back(std::move(e));

    json part = entity("partition/" + id, ns);
    if (owners.empty()) {
      json cell = json::array();
      for (const Vec2& p : voronoi_cell(sites, i, s.region.width, s.region.height)) {
        cell.push_back(vec3(p.x(), p.y(), 0.02));
      }
      part["lines"].push_back(line(1, cell, uav_color(roster, 0.5), 0.2));
    } else {
      json links = json::array();
      for (std::size_t j = 0; j < owners.size(); ++j) {
        if (owners[j] != static_cast<int>(i)) continue;
        const Vec3& p = tick.truth.targets[j].position;
        links.push_back(vec3(x, y, 0.02));
        links.push_back(vec3(p.x(), p.y(), p.z() + 0.02));
      }
      if (!links.empty()) part["lines"].push_back(line(2, links, uav_color(roster, 0.5), 0.2));
    }
    entities.push_back(std::move(part));
  }

  json ages = json::array();
  double max_age = 0.0;
  for (const TargetTruth& t : tick.truth.targets) {
    const double age = time - last_covered_.at(t.target);
    const bool covered = covered_.at(t.target);
    max_age = std::max(max_age, age);
    ages.push_back({{"id", t.target}, {"age_s", age}, {"covered", covered}});
    json e = entity("target/" + std::to_string(t.target), ns);
    e["metadata"] = {{{"key", "age_s"}, {"value", std::to_string(age)}}};
    e["spheres"].push_back({{"pose", pose(t.position.x(), t.position.y(), t.position.z() + 1.0)},
                            {"size", vec3(2, 2, 2)},
                            {"color", covered ? color(0.2, 0.8, 0.2) : color(0.9, 0.2, 0.2)}});
    char label[64];
    std::snprintf(label, sizeof label, "T%d  %.0f s", t.target, age);
    e["texts"].push_back(text(t.position.x(), t.position.y(), t.position.z() + 3.0, label));
    entities.push_back(std::move(e));
  }

  const json scene = {{"deletions", {{{"timestamp", stamp(ns)}, {"type", 1}, {"id", ""}}}},
                      {"entities", std::move(entities)}};
  out_.broadcast_time(ns);
  out_.publish(kSceneChannel, ns, scene.dump());
  out_.publish(kTauChannel, ns,
               json{{"timestamp", stamp(ns)}, {"time_s", time}, {"tau_so_far_s", tick.tau_so_far}}.dump());
  out_.publish(kTargetAgeChannel, ns,
               json{{"timestamp", stamp(ns)}, {"time_s", time}, {"max_age_s", max_age},
                    {"targets", std::move(ages)}}
                   .dump());
  json links = json::array();
  for (const auto& [topic, account] : tick.topics) {
    if (account.expected <= 0) continue;
    links.push_back({{"topic", topic},
                     {"from", sender_of(topic)},
                     {"to", "monitor"},
                     {"received", account.received},
                     {"expected", account.expected},
                     {"delivery", static_cast<double>(account.received) /
                                      static_cast<double>(account.expected)}});
  }
  out_.publish(kLinksChannel, ns,
               json{{"timestamp", stamp(ns)}, {"time_s", time}, {"links", std::move(links)}}.dump());
}

}  // namespace uavcov::foxglove
