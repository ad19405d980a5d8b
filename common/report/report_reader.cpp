#include "report_reader.hpp"

#include "report_format.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>

namespace uavcov {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportReadError(path.string() + ": cannot read (not a complete report folder?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One JSON object of report.json with the path of keys that leads to it, so that every error
// says which key was wrong.
class Fields {
 public:
  Fields(const fs::path& file, const Json& object, std::string path)
      : file_(file), object_(object), path_(std::move(path)) {
    if (!object_.is_object()) fail("", "an object", object_);
  }

  const Json& at(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) {
      throw ReportReadError(file_.string() + ": no key '" + name(key) + "'");
    }
    return *it;
  }

  double number(const char* key) const {
    const Json& v = at(key);
    if (!v.is_number()) fail(key, "a number", v);
    return v.get<double>();
  }
  std::optional<double> number_or_null(const char* key) const {
    const Json& v = at(key);
    if (v.is_null()) return std::nullopt;
    if (!v.is_number()) fail(key, "a number or null", v);
    return v.get<double>();
  }
  std::int64_t integer(const char* key) const {
    const Json& v = at(key);
    if (!v.is_number_integer()) fail(key, "an integer", v);
    return v.get<std::int64_t>();
  }
  int small_integer(const char* key) const {
    const std::int64_t v = integer(key);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      fail(key, "an integer of 32 bits", at(key));
    }
    return static_cast<int>(v);
  }
  std::uint64_t unsigned_integer(const char* key) const {
    const Json& v = at(key);
    if (!v.is_number_unsigned()) fail(key, "an integer of 0 or more", v);
    return v.get<std::uint64_t>();
  }
  std::string text(const char* key) const {
    const Json& v = at(key);
    if (!v.is_string()) fail(key, "a string", v);
    return v.get<std::string>();
  }
  bool flag(const char* key) const {
    const Json& v = at(key);
    if (!v.is_boolean()) fail(key, "true or false", v);
    return v.get<bool>();
  }
  Fields object(const char* key) const { return Fields(file_, at(key), name(key)); }
  const Json& array(const char* key) const {
    const Json& v = at(key);
    if (!v.is_array()) fail(key, "an array", v);
    return v;
  }
  Fields element(const char* key, std::size_t i, const Json& v) const {
    return Fields(file_, v, name(key) + "[" + std::to_string(i) + "]");
  }
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const Json& found) const {
    const std::string where = key.empty() ? path_ : name(key);
    throw ReportReadError(file_.string() + ": key '" + (where.empty() ? "(top)" : where) +
                          "': expected " + expected + ", found " + found.dump());
  }

  const Json& json() const { return object_; }

 private:
  const fs::path& file_;
  const Json& object_;
  std::string path_;
};

TargetRevisitStats read_stats(const Fields& f) {
  TargetRevisitStats s;
  s.id = f.small_integer("id");
  s.visits = f.small_integer("visits");
  s.first_visit = f.number_or_null("first_visit_s");
  s.max_gap = f.number("max_gap_s");
  s.mean_gap = f.number("mean_gap_s");
  s.p95_gap = f.number("p95_gap_s");
  s.gap_count = f.small_integer("gaps");
  return s;
}

void read_json(const fs::path& file, MissionReport& r) {
  Json j;
  try {
    j = Json::parse(read_text(file));
  } catch (const Json::parse_error& e) {
    throw ReportReadError(file.string() + ": not JSON: " + e.what());
  }
  const Fields top(file, j, "");
  const std::string schema = top.text("schema");
  if (schema != kReportSchema) {
    throw ReportReadError(file.string() + ": key 'schema': expected \"" + kReportSchema +
                          "\", found \"" + schema + "\" (written by another version of uavcov)");
  }
  r.scenario = top.text("scenario");
  r.algorithm = top.text("algorithm");
  r.seed = top.unsigned_integer("seed");
  r.runner = top.text("runner");
  r.duration = top.number("duration_s");
  r.dt = top.number("dt_s");
  const Fields camera = top.object("camera");
  r.camera_altitude = camera.number("altitude_m");
  r.camera_fov = camera.number("fov_rad");
  const Fields region = top.object("region");
  r.region_width = region.number("width_m");
  r.region_height = region.number("height_m");
  r.observed_from = top.number("observed_from_s");
  r.observed_to = top.number("observed_to_s");
  r.ticks_recorded = top.integer("ticks_recorded");
  const std::int64_t missed = top.integer("ticks_missed");
  const Json& ranges = top.array("missed_tick_ranges");
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const Json& range = ranges[i];
    if (!range.is_array() || range.size() != 2 || !range[0].is_number_integer() ||
        !range[1].is_number_integer() || range[1].get<Tick>() < range[0].get<Tick>()) {
      top.fail("missed_tick_ranges[" + std::to_string(i) + "]",
               "[first, last] ticks, first <= last", range);
    }
    for (Tick k = range[0].get<Tick>(); k <= range[1].get<Tick>(); ++k) r.ticks_missed.push_back(k);
  }
  if (static_cast<std::int64_t>(r.ticks_missed.size()) != missed) {
    top.fail("ticks_missed",
             std::to_string(r.ticks_missed.size()) + " (the ticks of missed_tick_ranges)",
             top.at("ticks_missed"));
  }
  r.max_revisit = top.number("max_revisit_s");
  r.max_claimed_revisit = top.number("max_claimed_revisit_s");
  r.occluded_moments = top.integer("occluded_moments");
  const Json& targets = top.array("targets");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Fields t = top.element("targets", i, targets[i]);
    TargetReport target;
    target.truth = read_stats(t);
    target.occluded_ticks = t.small_integer("occluded_ticks");
    target.claimed = read_stats(t.object("claimed"));
    r.targets.push_back(target);
  }
  const Json& uavs = top.array("uavs");
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const Fields u = top.element("uavs", i, uavs[i]);
    UavReport uav;
    uav.id = u.small_integer("id");
    uav.distance = u.number("distance_m");
    uav.hold_time = u.number("hold_s");
    uav.idle_time = u.number("idle_s");
    uav.pursuit_switches = u.small_integer("pursuit_switches");
    uav.states = u.integer("states");
    uav.last_state_time = u.number_or_null("last_state_s");
    r.uavs.push_back(uav);
  }
  r.min_separation = top.number_or_null("min_separation_m");
  // Written since the count of close moments was kept: a folder from before has none (and null
  // is what a report read back from such a folder writes again).
  if (top.json().contains("close_moments") && !top.at("close_moments").is_null()) {
    r.close_moments = top.integer("close_moments");
  }
  const Fields search = top.object("search");
  r.paths_known = search.flag("paths_known");
  r.loss_summary.losses = search.small_integer("losses");
  r.loss_summary.found = search.small_integer("found_again");
  r.loss_summary.never_found = search.small_integer("never_found");
  r.loss_summary.median_search = search.number("median_search_s");
  r.loss_summary.max_search = search.number("max_search_s");
  r.loss_summary.total_search = search.number("total_search_s");
  const Fields topics = top.object("topics");
  for (const auto& [name, value] : topics.json().items()) {
    const Fields a(file, value, topics.name(name));
    r.topics[name] = {a.integer("expected"), a.integer("received"), a.integer("dropped_malformed")};
  }
  // Reports from before the links table have none.
  if (top.json().contains("links")) {
    const auto& links = top.array("links");
    for (std::size_t i = 0; i < links.size(); ++i) {
      const Fields l = top.element("links", i, links[i]);
      LinkReport link;
      link.from = l.small_integer("from");
      link.to = l.small_integer("to");
      link.sent = l.integer("sent");
      link.received = l.integer("received");
      link.delivery_ratio = l.number("delivery_ratio");
      link.longest_outage = l.number("longest_outage_s");
      link.median_age = l.number("median_age_s");
      link.ticks = l.integer("ticks");
      r.links.push_back(link);
    }
  }
  const Fields counters = top.object("counters");
  for (const auto& [name, value] : counters.json().items()) {
    if (counter_is_seconds(name) ? !value.is_number() : !value.is_number_integer()) {
      counters.fail(name, counter_is_seconds(name) ? "a number of seconds" : "an integer count",
                    value);
    }
    r.counters[name] = value.get<double>();
  }
  // Written since the mission's end and its lies were reported: a folder from before reads as a
  // complete mission with nothing dropped.
  if (top.json().contains("end")) {
    const Fields end = top.object("end");
    r.end.complete = end.flag("complete");
    r.end.by = end.text("by");
  }
  if (top.json().contains("team_changes")) {
    const Json& changes = top.array("team_changes");
    for (std::size_t i = 0; i < changes.size(); ++i) {
      const Fields c = top.element("team_changes", i, changes[i]);
      r.team_changes.push_back(
          {c.small_integer("uav"), c.number("left_s"), c.number_or_null("back_s")});
    }
  }
  for (const auto& [key, into] : {std::pair{"dropped", &r.dropped}, std::pair{"faults", &r.faults}}) {
    if (!top.json().contains(key)) continue;
    const Fields all = top.object(key);
    for (const auto& [receiver, value] : all.json().items()) {
      const Fields counts(file, value, all.name(receiver));
      for (const auto& [why, n] : counts.json().items()) (*into)[receiver][why] = counts.integer(why.c_str());
    }
  }
}

// The rows of a CSV the writer produced (no quoting: its fields never hold commas), checked
// against the expected header, and read field by field with the line number for errors.
class CsvRows {
 public:
  CsvRows(const fs::path& file, const std::string& header) : file_(file), in_(read_text(file)) {
    std::string first;
    std::getline(in_, first);
    if (first != header) {
      throw ReportReadError(file_.string() + " line 1: expected the header '" + header +
                            "', found '" + first + "'");
    }
    columns_ = split(header);
  }

  bool next() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      if (line.empty()) continue;
      fields_ = split(line);
      if (fields_.size() != columns_.size()) {
        throw ReportReadError(where() + ": expected " + std::to_string(columns_.size()) +
                              " fields, found " + std::to_string(fields_.size()));
      }
      return true;
    }
    return false;
  }

  const std::string& text(std::size_t i) const { return fields_[i]; }
  double number(std::size_t i) const {
    const std::string& f = fields_[i];
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    if (f.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) fail(i, "a number");
    return v;
  }
  std::optional<double> number_or_empty(std::size_t i) const {
    if (fields_[i].empty()) return std::nullopt;
    return number(i);
  }
  std::int32_t id(std::size_t i) const {
    std::int32_t v = 0;
    const std::string& f = fields_[i];
    const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc() || ptr != f.data() + f.size()) fail(i, "an integer id");
    return v;
  }
  std::vector<UavId> ids(std::size_t i) const {
    std::vector<UavId> v;
    const std::string& f = fields_[i];
    std::size_t from = 0;
    while (from < f.size()) {
      const std::size_t to = std::min(f.find(';', from), f.size());
      UavId id = 0;
      const auto [ptr, ec] = std::from_chars(f.data() + from, f.data() + to, id);
      if (from == to || ec != std::errc() || ptr != f.data() + to) fail(i, "ids separated by ';'");
      v.push_back(id);
      from = to + 1;
    }
    return v;
  }
  template <typename Enum>
  Enum choice(std::size_t i, std::initializer_list<Enum> values) const {
    std::string names;
    for (const Enum e : values) {
      if (fields_[i] == to_string(e)) return e;
      names += (names.empty() ? "" : ", ") + std::string(to_string(e));
    }
    fail(i, "one of " + names);
  }

  [[noreturn]] void fail(std::size_t i, const std::string& expected) const {
    throw ReportReadError(where() + ": column " + columns_[i] + ": expected " + expected +
                          ", found '" + fields_[i] + "'");
  }

 private:
  std::string where() const { return file_.string() + " line " + std::to_string(line_ + 1); }

  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      fields.push_back(
          line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
      if (comma == std::string::npos) return fields;
      from = comma + 1;
    }
  }

  fs::path file_;
  std::istringstream in_;
  std::vector<std::string> columns_;
  std::vector<std::string> fields_;
  std::size_t line_ = 0;  // lines after the header read so far
};

void read_tables(const fs::path& folder, MissionReport& r) {
  {
    CsvRows rows(folder / "visits.csv", "target_id,start_s,end_s,uav_ids");
    while (rows.next()) {
      r.visits.push_back({rows.id(0), rows.number(1), rows.number(2), rows.ids(3)});
    }
  }
  {
    CsvRows rows(folder / "gaps.csv", "target_id,start_s,end_s,length_s,kind");
    while (rows.next()) {
      rows.number(3);  // derived from start and end, but still a number
      r.gaps.push_back({rows.id(0), rows.number(1), rows.number(2),
                        rows.choice(4, {GapKind::leading, GapKind::interior, GapKind::trailing,
                                        GapKind::never_seen})});
    }
  }
  {
    CsvRows rows(folder / "losses.csv",
                 "target_id,searcher_uav,lost_s,found_s,found_by_uav,search_s");
    while (rows.next()) {
      TargetLoss l;
      l.target = rows.id(0);
      l.searcher = rows.id(1);
      l.start = rows.number(2);
      l.found = rows.number_or_empty(3);
      l.found_by = l.found ? rows.id(4) : 0;
      l.search_time = rows.number(5);
      r.losses.push_back(l);
    }
  }
  CsvRows rows(folder / "trajectories.csv",
               "time_s,entity,id,x_m,y_m,z_m,heading_rad,speed_mps,pursuit_target,mode");
  while (rows.next()) {
    TrajectoryRow t;
    t.time = rows.number(0);
    if (rows.text(1) != "uav" && rows.text(1) != "target") rows.fail(1, "uav or target");
    t.is_uav = rows.text(1) == "uav";
    t.id = rows.id(2);
    t.position = Vec3(rows.number(3), rows.number(4), rows.number(5));
    t.heading = rows.number(6);
    t.speed = rows.number(7);
    if (t.is_uav) {
      t.pursuit = rows.id(8);
      t.mode = rows.choice(9, {UavMode::idle, UavMode::pursuing, UavMode::avoiding,
                               UavMode::coverage, UavMode::no_world, UavMode::searching});
    }
    r.trajectories.push_back(t);
  }
}

}  // namespace

MissionReport read_report_folder(const fs::path& folder, ReportContent content) {
  MissionReport r;
  read_json(folder / "report.json", r);
  if (content == ReportContent::all) read_tables(folder, r);
  return r;
}

}  // namespace uavcov
