#include "scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace uavcov {
namespace {

const char* const kSource = "scenarios/fig9.yaml";

// A scenario that sets every key. Line numbers matter: the error table below names them.
const std::string kHead =
    "name: fig9\n"                                            // 1
    "description: \"Two UAVs, four targets, Algorithm 3\"\n"  // 2
    "duration: 500\n"                                         // 3
    "dt: 0.1\n"                                               // 4
    "seed: 7\n"                                               // 5
    "algorithm: voronoi\n"                                    // 6
    "region: {width: 100, height: 80}\n"                      // 7
    "terrain:\n"                                              // 8
    "  kind: procedural\n"                                    // 9
    "  z_safe: 4\n"                                           // 10
    "  seed: 3\n"                                             // 11
    "  hills: 5\n"                                            // 12
    "  max_height: 6.5\n"                                     // 13
    "  hill_radius: 12\n"                                     // 14
    "  ridges: 1\n"                                           // 15
    "  resolution: 0.5\n"                                     // 16
    "camera:\n"                                               // 17
    "  altitude: 25\n"                                        // 18
    "  fov_deg: 90\n"                                         // 19
    "uav:\n"                                                  // 20
    "  vmax: 1.5\n"                                           // 21
    "  umax: 0.3\n"                                           // 22
    "  d_safe: 4\n"                                           // 23
    "  avoidance: hold\n"                                     // 24
    "uncertainty:\n"                                          // 25
    "  shape: exponential\n"                                  // 26
    "  hold: 12\n"                                            // 27
    "  rate: 0.05\n"                                          // 28
    "estimation:\n"                                           // 29
    "  speed_error: 0.2\n"                                    // 30
    "  position_error: 0.5\n"                                 // 31
    "  paths_known: false\n"                                  // 32
    "coverage_path:\n"                                        // 33
    "  lane_spacing: 30\n"                                    // 34
    "  margin: 10\n"                                          // 35
    "output:\n"                                               // 36
    "  trajectory_period: 1\n"                                // 37
    "team:\n"                                                 // 38
    "  - {id: 1, position: [10, 10], heading_deg: 90}\n"      // 39
    "  - id: 2\n"                                             // 40
    "    position: [90, 70]\n"                                // 41
    "    heading_deg: -45\n";                                 // 42
const std::string kTargets =
    "targets:\n"                                                                 // 43
    "  - id: 1\n"                                                                // 44
    "    speed: 0.3\n"                                                           // 45
    "    phase: 0.25\n"                                                          // 46
    "    speed_variation: 0.05\n"                                                // 47
    "    path: {kind: back_and_forth, points: [[5, 10], [95, 40]]}\n"            // 48
    "  - id: 2\n"                                                                // 49
    "    path:\n"                                                                // 50
    "      kind: loop\n"                                                         // 51
    "      points:\n"                                                            // 52
    "        - [20, 20]\n"                                                       // 53
    "        - [80, 20]\n"                                                       // 54
    "        - [50, 60]\n"                                                       // 55
    "  - id: 3\n"                                                                // 56
    "    speed: 0.1\n"                                                           // 57
    "    path: {kind: circle, center: [50, 40], radius: 20, clockwise: true}\n"  // 58
    "  - id: 4\n"                                                                // 59
    "    path: {kind: polyline, points: [[0, 0], [100, 80]]}\n";                 // 60
const std::string kFull = kHead + kTargets;

// The smallest valid scenario: only the required keys.
const std::string kMinimal =
    "name: mini\n"
    "team:\n"
    "  - {id: 3, position: [1, 2]}\n"
    "targets:\n"
    "  - id: 9\n"
    "    path: {kind: loop, points: [[1, 1], [2, 1], [2, 2]]}\n";

// base with the single occurrence of `find` replaced; a test whose needle is missing or
// ambiguous fails rather than silently testing the unmodified file.
std::string replaced(const std::string& base, const std::string& find, const std::string& with) {
  const auto at = base.find(find);
  EXPECT_NE(at, std::string::npos) << "needle not found: " << find;
  if (at == std::string::npos) return base;
  EXPECT_EQ(base.find(find, at + 1), std::string::npos) << "needle not unique: " << find;
  return base.substr(0, at) + with + base.substr(at + find.size());
}

// The error a load must raise; a load that succeeds fails the calling test.
ScenarioError load_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario_text(yaml, kSource, overrides);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "the scenario loaded, but an error was expected";
  return ScenarioError("", -1, "", "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- a valid file ---------------------------------------------------------------------------

TEST(ScenarioLoader, FullScenarioLoadsEveryField) {
  const Scenario s = load_scenario_text(kFull, kSource);
  EXPECT_EQ(s.name, "fig9");
  EXPECT_EQ(s.description, "Two UAVs, four targets, Algorithm 3");
  EXPECT_EQ(s.source_path, kSource);
  EXPECT_DOUBLE_EQ(s.duration, 500.0);
  EXPECT_DOUBLE_EQ(s.dt, 0.1);
  EXPECT_EQ(s.tick_count(), 5000);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.algorithm, Algorithm::voronoi);
  EXPECT_DOUBLE_EQ(s.region.width, 100.0);
  EXPECT_DOUBLE_EQ(s.region.height, 80.0);

  EXPECT_EQ(s.terrain.kind, TerrainKind::procedural);
  EXPECT_DOUBLE_EQ(s.terrain.z_safe, 4.0);
  EXPECT_EQ(s.terrain.seed, 3u);
  EXPECT_EQ(s.terrain.hills, 5);
  EXPECT_DOUBLE_EQ(s.terrain.max_height, 6.5);
  EXPECT_DOUBLE_EQ(s.terrain.hill_radius, 12.0);
  EXPECT_EQ(s.terrain.ridges, 1);
  EXPECT_DOUBLE_EQ(s.terrain.resolution, 0.5);

  EXPECT_DOUBLE_EQ(s.camera.altitude, 25.0);
  EXPECT_DOUBLE_EQ(s.camera.fov, std::acos(-1.0) / 2.0);  // 90 degrees

  EXPECT_DOUBLE_EQ(s.uav.vmax, 1.5);
  EXPECT_DOUBLE_EQ(s.uav.umax, 0.3);
  EXPECT_DOUBLE_EQ(s.uav.d_safe, 4.0);
  EXPECT_EQ(s.uav.avoidance, AvoidanceMode::hold);

  EXPECT_EQ(s.uncertainty.shape, BetaShape::exponential);
  EXPECT_DOUBLE_EQ(s.uncertainty.hold, 12.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.rate, 0.05);

  EXPECT_DOUBLE_EQ(s.estimation.speed_error, 0.2);
  EXPECT_DOUBLE_EQ(s.estimation.position_error, 0.5);
  EXPECT_FALSE(s.estimation.paths_known);

  EXPECT_DOUBLE_EQ(s.coverage_path.lane_spacing, 30.0);
  EXPECT_DOUBLE_EQ(s.coverage_path.margin, 10.0);
  EXPECT_DOUBLE_EQ(s.output.trajectory_period, 1.0);

  ASSERT_EQ(s.uavs.size(), 2u);
  EXPECT_EQ(s.uavs[0].id, 1);
  EXPECT_EQ(s.uavs[0].position, Vec2(10, 10));
  EXPECT_DOUBLE_EQ(s.uavs[0].heading, std::acos(-1.0) / 2.0);
  EXPECT_EQ(s.uavs[1].id, 2);
  EXPECT_EQ(s.uavs[1].position, Vec2(90, 70));
  EXPECT_DOUBLE_EQ(s.uavs[1].heading, -std::acos(-1.0) / 4.0);

  ASSERT_EQ(s.targets.size(), 4u);
  const TargetSpec& t1 = s.targets[0];
  EXPECT_EQ(t1.id, 1);
  EXPECT_DOUBLE_EQ(t1.speed, 0.3);
  EXPECT_DOUBLE_EQ(t1.phase, 0.25);
  EXPECT_DOUBLE_EQ(t1.speed_variation, 0.05);
  EXPECT_EQ(t1.path.kind, PathKind::back_and_forth);
  ASSERT_EQ(t1.path.points.size(), 2u);
  EXPECT_EQ(t1.path.points[0], Vec2(5, 10));
  EXPECT_EQ(t1.path.points[1], Vec2(95, 40));

  const TargetSpec& t2 = s.targets[1];  // speed, phase, variation left to their defaults
  EXPECT_EQ(t2.id, 2);
  EXPECT_DOUBLE_EQ(t2.speed, TargetSpec{}.speed);
  EXPECT_DOUBLE_EQ(t2.phase, TargetSpec{}.phase);
  EXPECT_DOUBLE_EQ(t2.speed_variation, TargetSpec{}.speed_variation);
  EXPECT_EQ(t2.path.kind, PathKind::loop);
  ASSERT_EQ(t2.path.points.size(), 3u);
  EXPECT_EQ(t2.path.points[0], Vec2(20, 20));
  EXPECT_EQ(t2.path.points[1], Vec2(80, 20));
  EXPECT_EQ(t2.path.points[2], Vec2(50, 60));

  const TargetSpec& t3 = s.targets[2];
  EXPECT_EQ(t3.id, 3);
  EXPECT_DOUBLE_EQ(t3.speed, 0.1);
  EXPECT_EQ(t3.path.kind, PathKind::circle);
  EXPECT_EQ(t3.path.center, Vec2(50, 40));
  EXPECT_DOUBLE_EQ(t3.path.radius, 20.0);
  EXPECT_TRUE(t3.path.clockwise);
  EXPECT_TRUE(t3.path.points.empty());

  const TargetSpec& t4 = s.targets[3];
  EXPECT_EQ(t4.id, 4);
  EXPECT_EQ(t4.path.kind, PathKind::polyline);
  ASSERT_EQ(t4.path.points.size(), 2u);
  EXPECT_EQ(t4.path.points[0], Vec2(0, 0));  // the region's corners are inside it
  EXPECT_EQ(t4.path.points[1], Vec2(100, 80));
}

TEST(ScenarioLoader, MissingSectionsTakeTheDefaults) {
  const Scenario s = load_scenario_text(kMinimal, kSource);
  const Scenario d;
  EXPECT_EQ(s.name, "mini");
  EXPECT_EQ(s.description, "");
  EXPECT_DOUBLE_EQ(s.duration, d.duration);
  EXPECT_DOUBLE_EQ(s.dt, d.dt);
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_EQ(s.algorithm, d.algorithm);
  EXPECT_DOUBLE_EQ(s.region.width, d.region.width);
  EXPECT_DOUBLE_EQ(s.region.height, d.region.height);
  EXPECT_EQ(s.terrain.kind, TerrainKind::flat);
  EXPECT_DOUBLE_EQ(s.terrain.z_safe, d.terrain.z_safe);
  EXPECT_DOUBLE_EQ(s.camera.altitude, d.camera.altitude);
  EXPECT_DOUBLE_EQ(s.camera.fov, d.camera.fov);
  EXPECT_DOUBLE_EQ(s.uav.vmax, d.uav.vmax);
  EXPECT_DOUBLE_EQ(s.uav.umax, d.uav.umax);
  EXPECT_DOUBLE_EQ(s.uav.d_safe, d.uav.d_safe);
  EXPECT_EQ(s.uav.avoidance, d.uav.avoidance);
  EXPECT_EQ(s.uncertainty.shape, d.uncertainty.shape);
  EXPECT_DOUBLE_EQ(s.uncertainty.hold, d.uncertainty.hold);
  EXPECT_DOUBLE_EQ(s.uncertainty.rate, d.uncertainty.rate);
  EXPECT_DOUBLE_EQ(s.estimation.speed_error, d.estimation.speed_error);
  EXPECT_DOUBLE_EQ(s.estimation.position_error, d.estimation.position_error);
  EXPECT_EQ(s.estimation.paths_known, d.estimation.paths_known);
  EXPECT_EQ(s.estimation.initial, InitialBelief::measured);
  EXPECT_EQ(s.estimation.search, SearchMode::team);
  EXPECT_DOUBLE_EQ(s.estimation.help_age, 0.0);
  EXPECT_EQ(s.uav.avoidance, AvoidanceMode::keep_apart);
  EXPECT_DOUBLE_EQ(s.coverage_path.lane_spacing, d.coverage_path.lane_spacing);
  EXPECT_DOUBLE_EQ(s.coverage_path.margin, d.coverage_path.margin);
  EXPECT_DOUBLE_EQ(s.output.trajectory_period, d.output.trajectory_period);
  ASSERT_EQ(s.uavs.size(), 1u);
  EXPECT_EQ(s.uavs[0].id, 3);
  EXPECT_EQ(s.uavs[0].position, Vec2(1, 2));
  EXPECT_DOUBLE_EQ(s.uavs[0].heading, 0.0);
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(s.targets[0].speed, TargetSpec{}.speed);
  EXPECT_DOUBLE_EQ(s.targets[0].phase, TargetSpec{}.phase);
  EXPECT_DOUBLE_EQ(s.targets[0].speed_variation, TargetSpec{}.speed_variation);

  // The defaults are the paper's section 5 settings.
  EXPECT_DOUBLE_EQ(s.duration, 500.0);
  EXPECT_DOUBLE_EQ(s.camera.altitude, 20.0);
  EXPECT_DOUBLE_EQ(s.camera.fov, std::acos(-1.0) / 2.0);
  EXPECT_DOUBLE_EQ(s.uav.vmax, 1.0);
  EXPECT_DOUBLE_EQ(s.uav.umax, 0.2);
  EXPECT_DOUBLE_EQ(s.uncertainty.hold, 10.0);
  EXPECT_DOUBLE_EQ(s.estimation.speed_error, 0.1);
}

TEST(ScenarioLoader, EmptySectionsTakeTheDefaults) {
  const Scenario s = load_scenario_text(kMinimal + "uav:\ncamera: {}\ndescription:\n", kSource);
  EXPECT_DOUBLE_EQ(s.uav.vmax, UavLimits{}.vmax);
  EXPECT_DOUBLE_EQ(s.camera.altitude, CameraSpec{}.altitude);
  EXPECT_EQ(s.description, "");
}

TEST(ScenarioLoader, NumbersInOtherSpellings) {
  const Scenario s = load_scenario_text(
      replaced(replaced(kMinimal, "name: mini\n", "name: mini\nduration: 5e2\ndt: .5\n"), "[1, 2]",
               "[+1., 2]"),
      kSource);
  EXPECT_DOUBLE_EQ(s.duration, 500.0);
  EXPECT_DOUBLE_EQ(s.dt, 0.5);
  EXPECT_EQ(s.tick_count(), 1000);
  EXPECT_EQ(s.uavs[0].position, Vec2(1, 2));
}

TEST(ScenarioLoader, TickCountRoundsAnInexactRatio) {
  // 0.3 / 0.1 is 2.9999999999999996 in binary: within the tolerance, and it rounds to 3.
  const Scenario s = load_scenario_text(
      replaced(kMinimal, "name: mini\n", "name: mini\nduration: 0.3\n"), kSource);
  EXPECT_EQ(s.tick_count(), 3);
  EXPECT_DOUBLE_EQ(s.time_of(s.tick_count()), 0.30000000000000004);
}

TEST(ScenarioLoader, EveryEnumNameLoadsAndPrintsBack) {
  for (Algorithm a : {Algorithm::single_uav, Algorithm::gamma_matrix, Algorithm::voronoi,
                      Algorithm::coverage_path, Algorithm::rollout}) {
    const Scenario s = load_scenario_text(kMinimal + "algorithm: " + to_string(a) + "\n", kSource);
    EXPECT_EQ(s.algorithm, a) << to_string(a);
  }
  for (BetaShape b : {BetaShape::linear, BetaShape::quadratic, BetaShape::exponential}) {
    const Scenario s =
        load_scenario_text(kMinimal + "uncertainty: {shape: " + to_string(b) + "}\n", kSource);
    EXPECT_EQ(s.uncertainty.shape, b) << to_string(b);
  }
  for (AvoidanceMode m :
       {AvoidanceMode::hold, AvoidanceMode::back_away, AvoidanceMode::keep_apart}) {
    const Scenario s =
        load_scenario_text(kMinimal + "uav: {avoidance: " + to_string(m) + "}\n", kSource);
    EXPECT_EQ(s.uav.avoidance, m) << to_string(m);
  }
  for (SearchMode m : {SearchMode::alone, SearchMode::team, SearchMode::front, SearchMode::likely}) {
    const Scenario s = load_scenario_text(
        kMinimal + "estimation: {search: " + to_string(m) + ", help_age: 45}\n", kSource);
    EXPECT_EQ(s.estimation.search, m) << to_string(m);
    EXPECT_DOUBLE_EQ(s.estimation.help_age, 45.0);
  }
  for (InitialBelief b : {InitialBelief::measured, InitialBelief::exact}) {
    const Scenario s =
        load_scenario_text(kMinimal + "estimation: {initial: " + to_string(b) + "}\n", kSource);
    EXPECT_EQ(s.estimation.initial, b) << to_string(b);
  }
  EXPECT_STREQ(to_string(Algorithm::single_uav), "single");
  EXPECT_STREQ(to_string(Algorithm::gamma_matrix), "gamma_matrix");
  EXPECT_STREQ(to_string(Algorithm::voronoi), "voronoi");
  EXPECT_STREQ(to_string(Algorithm::coverage_path), "coverage_path");
  EXPECT_STREQ(to_string(Algorithm::rollout), "rollout");
  EXPECT_STREQ(to_string(BetaShape::linear), "linear");
  EXPECT_STREQ(to_string(BetaShape::quadratic), "quadratic");
  EXPECT_STREQ(to_string(BetaShape::exponential), "exponential");
  EXPECT_STREQ(to_string(PathKind::polyline), "polyline");
  EXPECT_STREQ(to_string(PathKind::loop), "loop");
  EXPECT_STREQ(to_string(PathKind::back_and_forth), "back_and_forth");
  EXPECT_STREQ(to_string(PathKind::circle), "circle");
  EXPECT_STREQ(to_string(AvoidanceMode::hold), "hold");
  EXPECT_STREQ(to_string(AvoidanceMode::back_away), "back_away");
  EXPECT_STREQ(to_string(AvoidanceMode::keep_apart), "keep_apart");
  EXPECT_STREQ(to_string(InitialBelief::measured), "measured");
  EXPECT_STREQ(to_string(InitialBelief::exact), "exact");
  EXPECT_STREQ(to_string(TerrainKind::flat), "flat");
  EXPECT_STREQ(to_string(TerrainKind::procedural), "procedural");
  EXPECT_STREQ(to_string(TerrainKind::grid_file), "grid");
}

TEST(ScenarioLoader, GridTerrainFileIsRelativeToTheScenarioFolder) {
  const std::string grid =
      "terrain: {kind: grid, file: dem.asc, height_scale: 2, height_offset: -1.5, z_safe: 3}\n";
  const Scenario s = load_scenario_text(kMinimal + grid, "scenarios/uneven/fig10.yaml");
  EXPECT_EQ(s.terrain.kind, TerrainKind::grid_file);
  EXPECT_EQ(s.terrain.file, "scenarios/uneven/dem.asc");
  EXPECT_DOUBLE_EQ(s.terrain.height_scale, 2.0);
  EXPECT_DOUBLE_EQ(s.terrain.height_offset, -1.5);
  EXPECT_DOUBLE_EQ(s.terrain.z_safe, 3.0);

  EXPECT_EQ(load_scenario_text(kMinimal + "terrain: {kind: grid, file: ../dem/a.asc}\n",
                               "scenarios/uneven/fig10.yaml")
                .terrain.file,
            "scenarios/dem/a.asc");
  EXPECT_EQ(load_scenario_text(kMinimal + "terrain: {kind: grid, file: /data/dem.tif}\n",
                               "scenarios/fig10.yaml")
                .terrain.file,
            "/data/dem.tif");
  EXPECT_EQ(load_scenario_text(kMinimal + "terrain: {kind: grid, file: dem.asc}\n", "fig10.yaml")
                .terrain.file,
            "dem.asc");
}

// ---- the error message ----------------------------------------------------------------------

TEST(ScenarioLoader, ErrorMessageNamesFileLineKeyExpectedAndFound) {
  const ScenarioError e = load_error(replaced(kFull, "vmax: 1.5", "vmax: -1"));
  EXPECT_STREQ(e.what(),
               "scenarios/fig9.yaml:21: uav.vmax: expected a number in (0, 10000] (m/s), got '-1'");
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.line(), 21);
  EXPECT_EQ(e.key(), "uav.vmax");
  EXPECT_EQ(e.expected(), "a number in (0, 10000] (m/s)");
  EXPECT_EQ(e.found(), "-1");
  EXPECT_EQ(e.override_text(), "");
}

TEST(ScenarioLoader, OnlyTheFirstErrorIsReported) {
  const ScenarioError e =
      load_error(replaced(replaced(kFull, "vmax: 1.5", "vmax: -1"), "seed: 7", "seed: -7"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "seed");
}

TEST(ScenarioLoader, MissingRequiredKeyHasNoLineAndSaysNothingWasFound) {
  const ScenarioError e = load_error(replaced(kFull, "name: fig9\n", ""));
  EXPECT_EQ(e.key(), "name");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.found(), "");
  EXPECT_STREQ(e.what(),
               "scenarios/fig9.yaml: name: expected a non-empty string (required), got nothing");
}

// ---- every validation rule ------------------------------------------------------------------

struct BadCase {
  std::string name;      // test name
  std::string find;      // replaced in kFull ...
  std::string with;      // ... by this
  std::string key;       // expected ScenarioError::key()
  int line;              // expected ScenarioError::line()
  std::string expected;  // must appear in ScenarioError::expected()
  std::string found;     // must appear in ScenarioError::found() (empty: found() is empty)
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, ReportsKeyLineExpectedAndFound) {
  const BadCase& c = GetParam();
  const ScenarioError e = load_error(replaced(kFull, c.find, c.with));
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_EQ(e.line(), c.line);
  EXPECT_TRUE(contains(e.expected(), c.expected)) << "expected() = " << e.expected();
  if (c.found.empty()) {
    EXPECT_EQ(e.found(), "");
  } else {
    EXPECT_TRUE(contains(e.found(), c.found)) << "found() = " << e.found();
  }
  EXPECT_TRUE(contains(e.what(), c.key)) << e.what();
  EXPECT_EQ(e.override_text(), "");
}

const std::string kTeam =
    "team:\n"
    "  - {id: 1, position: [10, 10], heading_deg: 90}\n"
    "  - id: 2\n"
    "    position: [90, 70]\n"
    "    heading_deg: -45\n";
const std::string kProcedural =
    "  kind: procedural\n  z_safe: 4\n  seed: 3\n  hills: 5\n  max_height: 6.5\n"
    "  hill_radius: 12\n  ridges: 1\n  resolution: 0.5\n";

INSTANTIATE_TEST_SUITE_P(
    Rules, BadScenario,
    ::testing::Values(
        // top level
        BadCase{"NameMissing", "name: fig9\n", "", "name", 0, "required", ""},
        BadCase{"NameEmpty", "name: fig9", "name: ''", "name", 1, "non-empty string", "\"\""},
        BadCase{"NameIsAMap", "name: fig9", "name: {a: 1}", "name", 1, "string", "{a: 1}"},
        BadCase{"DescriptionIsASequence", "description: \"Two UAVs, four targets, Algorithm 3\"",
                "description: [a, b]", "description", 2, "a string", "[a, b]"},
        BadCase{"UnknownTopLevelKey", "seed: 7", "seeed: 7", "seeed", 5, "seed, algorithm",
                "seeed"},
        BadCase{"DuplicateKey", "seed: 7\n", "seed: 7\nseed: 8\n", "seed", 6, "line 5", "seed"},
        BadCase{"DurationNegative", "duration: 500", "duration: -5", "duration", 3,
                "a positive number (s)", "-5"},
        BadCase{"DurationNotANumber", "duration: 500", "duration: long", "duration", 3,
                "a positive number (s)", "long"},
        BadCase{"DurationQuoted", "duration: 500", "duration: \"500\"", "duration", 3,
                "a positive number", "\"500\""},
        BadCase{"DurationInfinite", "duration: 500", "duration: .inf", "duration", 3,
                "a positive number", ".inf"},
        BadCase{"DurationIsASequence", "duration: 500", "duration: [500]", "duration", 3,
                "a positive number", "[500]"},
        BadCase{"DtNaN", "dt: 0.1", "dt: .nan", "dt", 4, "a positive number (s)", ".nan"},
        BadCase{"DtZero", "dt: 0.1", "dt: 0", "dt", 4, "a positive number (s)", "0"},
        BadCase{"DtLongerThanDuration", "dt: 0.1", "dt: 600", "dt", 4,
                "no longer than duration (500 s)", "600"},
        BadCase{"DtDoesNotDivideDuration", "dt: 0.1", "dt: 0.3", "dt", 4, "whole number of ticks",
                "0.3"},
        BadCase{"SeedNegative", "seed: 7", "seed: -1", "seed", 5, "non-negative integer", "-1"},
        BadCase{"SeedFractional", "seed: 7", "seed: 1.5", "seed", 5, "non-negative integer", "1.5"},
        BadCase{"AlgorithmUnknown", "algorithm: voronoi", "algorithm: vornoi", "algorithm", 6,
                "single | gamma_matrix | voronoi | coverage_path | rollout", "vornoi"},
        BadCase{"SingleNeedsExactlyOneUav", "algorithm: voronoi", "algorithm: single", "team", 38,
                "exactly one UAV", "2 UAVs"},
        // region
        BadCase{"RegionWidthZero", "{width: 100,", "{width: 0,", "region.width", 7,
                "a number in (0, 1e+06] (m)", "0"},
        BadCase{"RegionHeightNegative", "height: 80}", "height: -80}", "region.height", 7,
                "a number in (0, 1e+06] (m)", "-80"},
        BadCase{"RegionIsASequence", "region: {width: 100, height: 80}", "region: [100, 80]",
                "region", 7, "a map with keys width, height", "[100, 80]"},
        BadCase{"RegionUnknownKey", "height: 80}", "height: 80, depth: 3}", "region.depth", 7,
                "width, height", "depth"},
        // terrain
        BadCase{"TerrainKindUnknown", "kind: procedural", "kind: hilly", "terrain.kind", 9,
                "flat | procedural | grid", "hilly"},
        BadCase{"TerrainFlatRejectsProceduralKeys", "kind: procedural", "kind: flat",
                "terrain.seed", 11, "one of the keys kind, z_safe", "seed"},
        BadCase{"TerrainZSafeNegative", "z_safe: 4", "z_safe: -1", "terrain.z_safe", 10,
                "a number in [0, 1e+05] (m)", "-1"},
        BadCase{"TerrainSeedNegative", "  seed: 3", "  seed: -3", "terrain.seed", 11,
                "non-negative integer", "-3"},
        BadCase{"TerrainHillsNegative", "hills: 5", "hills: -1", "terrain.hills", 12,
                "an integer in [0, 1000]", "-1"},
        BadCase{"TerrainHillsFractional", "hills: 5", "hills: 2.5", "terrain.hills", 12,
                "an integer in [0, 1000]", "2.5"},
        BadCase{"TerrainMaxHeightNegative", "max_height: 6.5", "max_height: -1",
                "terrain.max_height", 13, "a number in [0, 1e+05] (m)", "-1"},
        BadCase{"TerrainHillRadiusZero", "hill_radius: 12", "hill_radius: 0", "terrain.hill_radius",
                14, "a positive number (m)", "0"},
        BadCase{"TerrainRidgesNotANumber", "ridges: 1", "ridges: some", "terrain.ridges", 15,
                "an integer in [0, 1000]", "some"},
        BadCase{"TerrainResolutionZero", "resolution: 0.5", "resolution: 0", "terrain.resolution",
                16, "a number in (0, 1e+06] (m)", "0"},
        BadCase{"TerrainGridNeedsAFile", kProcedural, "  kind: grid\n  z_safe: 4\n", "terrain.file",
                8, "required", ""},
        BadCase{"TerrainGridFileEmpty", kProcedural, "  kind: grid\n  file: ''\n", "terrain.file",
                10, "a non-empty string", "\"\""},
        BadCase{"TerrainGridRejectsHills", kProcedural,
                "  kind: grid\n  file: dem.asc\n  hills: 3\n", "terrain.hills", 11,
                "file, height_scale, height_offset, resolution", "hills"},
        BadCase{"TerrainGridScaleNotANumber", kProcedural,
                "  kind: grid\n  file: dem.asc\n  height_scale: big\n", "terrain.height_scale", 11,
                "a finite number", "big"},
        // camera
        BadCase{"CameraAltitudeZero", "altitude: 25", "altitude: 0", "camera.altitude", 18,
                "a number in (0, 1e+05] (m)", "0"},
        BadCase{"CameraFov180", "fov_deg: 90", "fov_deg: 180", "camera.fov_deg", 19,
                "a number in (0, 180) (degrees)", "180"},
        BadCase{"CameraFovZero", "fov_deg: 90", "fov_deg: 0", "camera.fov_deg", 19,
                "a number in (0, 180) (degrees)", "0"},
        BadCase{"CameraFovInRadiansKey", "fov_deg: 90", "fov: 1.57", "camera.fov", 19,
                "altitude, fov_deg", "fov"},
        // uav
        BadCase{"UavVmaxNegative", "vmax: 1.5", "vmax: -1", "uav.vmax", 21,
                "a number in (0, 10000] (m/s)", "-1"},
        BadCase{"UavUmaxZero", "umax: 0.3", "umax: 0", "uav.umax", 22, "a positive number (rad/s)",
                "0"},
        BadCase{"UavDSafeNegative", "d_safe: 4", "d_safe: -4", "uav.d_safe", 23,
                "a number in [0, 1e+06] (m)", "-4"},
        BadCase{"UavAvoidanceUnknown", "avoidance: hold", "avoidance: stop", "uav.avoidance", 24,
                "hold | back_away | keep_apart", "stop"},
        BadCase{"UavTypoKey", "vmax: 1.5", "vmx: 1.5", "uav.vmx", 21,
                "vmax, umax, d_safe, avoidance", "vmx"},
        BadCase{"UavKeyNotAScalar", "  vmax: 1.5", "  [vmax]: 1.5", "uav", 21, "a plain key",
                "[vmax]"},
        // uncertainty, estimation, coverage path, output
        BadCase{"UncertaintyShapeUnknown", "shape: exponential", "shape: cubic",
                "uncertainty.shape", 26, "linear | quadratic | exponential", "cubic"},
        BadCase{"UncertaintyHoldNegative", "hold: 12", "hold: -12", "uncertainty.hold", 27,
                "a non-negative number (s)", "-12"},
        BadCase{"UncertaintyRateZero", "rate: 0.05", "rate: 0", "uncertainty.rate", 28,
                "a positive number", "0"},
        BadCase{"EstimationSpeedErrorNegative", "speed_error: 0.2", "speed_error: -0.1",
                "estimation.speed_error", 30, "a non-negative number (m/s)", "-0.1"},
        BadCase{"EstimationPositionErrorNegative", "position_error: 0.5", "position_error: -0.5",
                "estimation.position_error", 31, "a non-negative number (m)", "-0.5"},
        BadCase{"EstimationPathsKnownNotABoolean", "paths_known: false", "paths_known: yes",
                "estimation.paths_known", 32, "true or false", "yes"},
        BadCase{"EstimationInitialUnknown", "paths_known: false", "initial: guessed",
                "estimation.initial", 32, "measured | exact", "guessed"},
        BadCase{"EstimationSearchUnknown", "paths_known: false", "search: everyone",
                "estimation.search", 32, "alone | team | front | likely", "everyone"},
        BadCase{"EstimationHelpAgeNegative", "paths_known: false", "help_age: -5",
                "estimation.help_age", 32, "a non-negative number (s, 0 = no bound)", "-5"},
        BadCase{"EstimationIsAScalar",
                "estimation:\n  speed_error: 0.2\n  position_error: 0.5\n"
                "  paths_known: false\n",
                "estimation: 0.1\n", "estimation", 29, "speed_error, position_error, paths_known",
                "0.1"},
        BadCase{"CoverageLaneSpacingNegative", "lane_spacing: 30", "lane_spacing: -30",
                "coverage_path.lane_spacing", 34, "a number in [0, 1e+06] (m, 0 = automatic)", "-30"},
        BadCase{"CoverageMarginNegative", "margin: 10", "margin: -10", "coverage_path.margin", 35,
                "a number in [0, 1e+06] (m, 0 = automatic)", "-10"},
        BadCase{"OutputPeriodNegative", "trajectory_period: 1", "trajectory_period: -1",
                "output.trajectory_period", 37, "a non-negative number (s", "-1"},
        BadCase{"OutputUnknownKey", "trajectory_period: 1", "period: 1", "output.period", 37,
                "trajectory_period", "period"},
        // team
        BadCase{"TeamMissing", kTeam, "", "team", 0, "required", ""},
        BadCase{"TeamEmpty", kTeam, "team: []\n", "team", 38, "a non-empty sequence", "[]"},
        BadCase{"TeamIsAMap", kTeam, "team: {id: 1}\n", "team", 38, "a non-empty sequence",
                "{id: 1}"},
        BadCase{"UavNotAMap", "  - {id: 1, position: [10, 10], heading_deg: 90}", "  - 5",
                "team[0]", 39, "a map with keys id, position, heading_deg", "5"},
        BadCase{"UavIdMissing", "{id: 1, position: [10, 10],", "{position: [10, 10],", "team[0].id",
                39, "required", ""},
        BadCase{"UavIdZero", "{id: 1, position: [10, 10],", "{id: 0, position: [10, 10],",
                "team[0].id", 39, "a positive integer", "0"},
        BadCase{"UavIdNotAnInteger", "{id: 1, position: [10, 10],", "{id: one, position: [10, 10],",
                "team[0].id", 39, "a positive integer", "one"},
        BadCase{"UavIdDuplicate", "  - id: 2\n    position", "  - id: 1\n    position",
                "team[1].id", 40, "team[0] has id 1", "1"},
        BadCase{"UavPositionMissing", "    position: [90, 70]\n", "", "team[1].position", 40,
                "required", ""},
        BadCase{"UavPositionThreeNumbers", "position: [90, 70]", "position: [90, 70, 3]",
                "team[1].position", 41, "a point [x, y]", "[90, 70, 3]"},
        BadCase{"UavPositionNotANumber", "position: [90, 70]", "position: [90, north]",
                "team[1].position", 41, "a point [x, y]", "[90, north]"},
        BadCase{"UavPositionOutsideRegion", "position: [90, 70]", "position: [90, 90]",
                "team[1].position", 41, "inside the region [0, 100] x [0, 80] m", "[90, 90]"},
        BadCase{"UavPositionNegative", "position: [10, 10]", "position: [-0.5, 10]",
                "team[0].position", 39, "inside the region", "[-0.5, 10]"},
        BadCase{"UavHeadingNotANumber", "heading_deg: -45", "heading_deg: north",
                "team[1].heading_deg", 42, "a number in [-360, 360] (degrees)", "north"},
        BadCase{"UavHeadingInRadiansKey", "heading_deg: -45", "heading: -0.78", "team[1].heading",
                42, "id, position, heading_deg", "heading"},
        // targets
        BadCase{"TargetsMissing", kTargets, "", "targets", 0, "required", ""},
        BadCase{"TargetsEmpty", kTargets, "targets: []\n", "targets", 43, "a non-empty sequence",
                "[]"},
        BadCase{"TargetUnknownKey", "  - id: 4\n", "  - kind: 4\n", "targets[3].kind", 59,
                "id, speed, phase, speed_variation, path", "kind"},
        BadCase{"TargetIdMissing", "  - id: 4\n    path:", "  - path:", "targets[3].id", 59,
                "required", ""},
        BadCase{"TargetIdNegative", "  - id: 4\n", "  - id: -4\n", "targets[3].id", 59,
                "a positive integer", "-4"},
        BadCase{"TargetIdDuplicate", "  - id: 3\n", "  - id: 2\n", "targets[2].id", 56,
                "targets[1] has id 2", "2"},
        BadCase{"TargetSpeedNegative", "speed: 0.3", "speed: -0.3", "targets[0].speed", 45,
                "a non-negative number (m/s)", "-0.3"},
        BadCase{"TargetSpeedNotBelowVmax", "speed: 0.3", "speed: 1.5", "targets[0].speed", 45,
                "below uav.vmax (1.5 m/s)", "1.5"},
        BadCase{"TargetPhaseOne", "phase: 0.25", "phase: 1", "targets[0].phase", 46,
                "a number in [0, 1)", "1"},
        BadCase{"TargetPhaseNegative", "phase: 0.25", "phase: -0.25", "targets[0].phase", 46,
                "a number in [0, 1)", "-0.25"},
        BadCase{"TargetSpeedVariationOne", "speed_variation: 0.05", "speed_variation: 1",
                "targets[0].speed_variation", 47, "a number in [0, 1)", "1"},
        BadCase{"TargetPathMissing", "    path: {kind: polyline, points: [[0, 0], [100, 80]]}\n",
                "", "targets[3].path", 59, "required", ""},
        BadCase{"PathIsAScalar", "path: {kind: polyline, points: [[0, 0], [100, 80]]}",
                "path: polyline", "targets[3].path", 60, "a path map {kind, points}", "polyline"},
        BadCase{"PathKindMissing", "{kind: polyline, points:", "{points:", "targets[3].path.kind",
                60, "polyline | loop | back_and_forth | circle", ""},
        BadCase{"PathKindUnknown", "{kind: polyline,", "{kind: zigzag,", "targets[3].path.kind", 60,
                "polyline | loop | back_and_forth | circle", "zigzag"},
        BadCase{"PolylineOnePoint", "points: [[0, 0], [100, 80]]", "points: [[0, 0]]",
                "targets[3].path.points", 60, "at least 2 points", "1 point"},
        BadCase{"BackAndForthOnePoint", "points: [[5, 10], [95, 40]]", "points: [[5, 10]]",
                "targets[0].path.points", 48, "at least 2 points", "1 point"},
        BadCase{"LoopTwoPoints", "        - [50, 60]\n", "", "targets[1].path.points", 52,
                "at least 3 points", "2 points"},
        BadCase{"PointsNotASequence", "points: [[0, 0], [100, 80]]", "points: 7",
                "targets[3].path.points", 60, "points [[x, y], ...]", "7"},
        BadCase{"PointsMissing", "{kind: polyline, points: [[0, 0], [100, 80]]}",
                "{kind: polyline}", "targets[3].path.points", 60, "required", ""},
        BadCase{"ConsecutiveIdenticalPoints", "        - [80, 20]\n", "        - [20, 20]\n",
                "targets[1].path.points[1]", 54, "zero-length segment", "[20, 20]"},
        BadCase{"LoopRepeatsItsFirstPoint", "        - [50, 60]\n",
                "        - [50, 60]\n        - [20, 20]\n", "targets[1].path.points[3]", 56,
                "do not repeat the first point", "[20, 20]"},
        BadCase{"PathPointOutsideRegion", "[95, 40]", "[95, 80.5]", "targets[0].path.points[1]", 48,
                "inside the region", "[95, 80.5]"},
        BadCase{"PathPointNegative", "[5, 10]", "[-1, 10]", "targets[0].path.points[0]", 48,
                "inside the region", "[-1, 10]"},
        BadCase{"PathPointNotANumber", "[95, 40]", "[95, x]", "targets[0].path.points[1]", 48,
                "a point [x, y]", "[95, x]"},
        BadCase{"PathPointInfinite", "[95, 40]", "[95, .inf]", "targets[0].path.points[1]", 48,
                "finite", "[95, .inf]"},
        BadCase{"PolylineRejectsRadius", "[100, 80]]}", "[100, 80]], radius: 3}",
                "targets[3].path.radius", 60, "one of the keys kind, points", "radius"},
        BadCase{"CircleRadiusZero", "radius: 20", "radius: 0", "targets[2].path.radius", 58,
                "a positive number (m)", "0"},
        BadCase{"CircleRadiusMissing", "radius: 20, ", "", "targets[2].path.radius", 58, "required",
                ""},
        BadCase{"CircleCenterMissing", "center: [50, 40], ", "", "targets[2].path.center", 58,
                "required", ""},
        BadCase{"CircleOutsideRegion", "radius: 20", "radius: 45", "targets[2].path", 58,
                "a circle that lies inside the region", "radius 45"},
        BadCase{"CircleClockwiseNotABoolean", "clockwise: true", "clockwise: maybe",
                "targets[2].path.clockwise", 58, "true or false", "maybe"},
        BadCase{"CircleRejectsPoints", "clockwise: true}", "clockwise: true, points: [[1, 1]]}",
                "targets[2].path.points", 58, "kind, center, radius, clockwise", "points"}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return p.param.name; });

TEST(ScenarioLoader, DefaultTargetSpeedIsCheckedAgainstVmax) {
  // Target 2 takes the default speed, 0.2 m/s; the file never wrote it, so the line is the
  // target's own.
  const ScenarioError e =
      load_error(replaced(replaced(kFull, "vmax: 1.5", "vmax: 0.2"), "speed: 0.3", "speed: 0.1"));
  EXPECT_EQ(e.key(), "targets[1].speed");
  EXPECT_EQ(e.line(), 49);
  EXPECT_TRUE(contains(e.found(), "0.2 (the default)")) << e.found();
}

TEST(ScenarioLoader, DocumentThatIsNotAMap) {
  const ScenarioError e = load_error("- 1\n- 2\n");
  EXPECT_EQ(e.key(), "");
  EXPECT_EQ(e.line(), 1);
  EXPECT_TRUE(contains(e.expected(), "a map of scenario sections"));
  EXPECT_EQ(e.found(), "[1, 2]");
}

TEST(ScenarioLoader, EmptyDocumentLacksTheName) {
  const ScenarioError e = load_error("# nothing yet\n");
  EXPECT_EQ(e.key(), "name");
  EXPECT_EQ(e.line(), 0);
}

TEST(ScenarioLoader, SecondDocumentIsAnError) {
  const ScenarioError e = load_error(kFull + "---\nname: other\n");
  EXPECT_EQ(e.line(), 61);  // the '---' that starts it
  EXPECT_TRUE(contains(e.expected(), "a single YAML document"));
}

// yaml-cpp 0.7's LoadAll never returns on this (found by tests/fuzz): an error, not a hang.
TEST(ScenarioLoader, ALoneCommaIsAnErrorNotAHang) {
  const ScenarioError e = load_error(",");
  EXPECT_EQ(e.line(), 1);
  EXPECT_TRUE(contains(e.expected(), "valid YAML"));
}

// ---- syntax errors and files ----------------------------------------------------------------

TEST(ScenarioLoader, SyntaxErrorGivesTheLine) {
  const ScenarioError e = load_error(replaced(kFull, "  avoidance: hold", "  avoidance: hold: x"));
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.line(), 24);
  EXPECT_EQ(e.key(), "");
  EXPECT_TRUE(contains(e.expected(), "valid YAML")) << e.expected();
  EXPECT_EQ(e.found(), "avoidance: hold: x");
  EXPECT_TRUE(contains(e.what(), "scenarios/fig9.yaml:24: expected valid YAML")) << e.what();
}

TEST(ScenarioLoader, BadIndentationGivesTheLine) {
  const ScenarioError e = load_error(replaced(kFull, "  umax: 0.3", " umax: 0.3"));
  EXPECT_EQ(e.line(), 22);
  EXPECT_TRUE(contains(e.expected(), "valid YAML")) << e.expected();
}

class ScenarioFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("uavcov_loader_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(ScenarioFile, LoadsFromDiskAndResolvesTheGridFile) {
  const std::string path = write("fig10.yaml", kMinimal + "terrain: {kind: grid, file: dem.asc}\n");
  const Scenario s = load_scenario_file(path, {"uav.vmax=0.5"});
  EXPECT_EQ(s.source_path, path);
  EXPECT_EQ(s.terrain.file, (dir_ / "dem.asc").lexically_normal().string());
  EXPECT_DOUBLE_EQ(s.uav.vmax, 0.5);
}

TEST_F(ScenarioFile, ErrorNamesThePathGiven) {
  const std::string path = write("bad.yaml", replaced(kFull, "umax: 0.3", "umax: fast"));
  try {
    load_scenario_file(path);
    FAIL() << "loaded a bad file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 22);
    EXPECT_EQ(std::string(e.what()).rfind(path + ":22: uav.umax: expected", 0), 0u) << e.what();
  }
}

TEST_F(ScenarioFile, MissingFileIsAClearError) {
  const std::string path = (dir_ / "no_such.yaml").string();
  try {
    load_scenario_file(path);
    FAIL() << "loaded a file that does not exist";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_TRUE(contains(e.what(), path)) << e.what();
    EXPECT_TRUE(contains(e.what(), "No such file")) << e.what();
  }
}

TEST_F(ScenarioFile, DirectoryIsNotAScenario) {
  try {
    load_scenario_file(dir_.string());
    FAIL() << "loaded a directory";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), dir_.string());
    EXPECT_EQ(e.found(), "a directory");
  }
}

// ---- --set overrides ------------------------------------------------------------------------

TEST(ScenarioOverrides, ChangeValues) {
  const Scenario s =
      load_scenario_text(kFull, kSource,
                         {"uav.vmax=0.75", "team.1.position=[3,4]", "algorithm=gamma_matrix",
                          "targets.2.path.clockwise=false", "camera={altitude: 30, fov_deg: 60}",
                          "seed=42", "name=fig9 with spaces"});
  EXPECT_DOUBLE_EQ(s.uav.vmax, 0.75);
  EXPECT_DOUBLE_EQ(s.uav.umax, 0.3);  // the rest of the section is kept
  EXPECT_EQ(s.uavs[1].position, Vec2(3, 4));
  EXPECT_EQ(s.uavs[1].id, 2);
  EXPECT_EQ(s.algorithm, Algorithm::gamma_matrix);
  EXPECT_FALSE(s.targets[2].path.clockwise);
  EXPECT_DOUBLE_EQ(s.camera.altitude, 30.0);
  EXPECT_DOUBLE_EQ(s.camera.fov, std::acos(-1.0) / 3.0);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.name, "fig9 with spaces");
}

TEST(ScenarioOverrides, LaterOverrideWins) {
  const Scenario s = load_scenario_text(kFull, kSource, {"uav.vmax=0.75", "uav.vmax=2"});
  EXPECT_DOUBLE_EQ(s.uav.vmax, 2.0);
}

TEST(ScenarioOverrides, CreateAMissingSection) {
  const Scenario s = load_scenario_text(kMinimal + "output:\n", kSource,
                                        {"coverage_path.margin=3", "output.trajectory_period=0.5",
                                         "terrain.kind=procedural", "terrain.hills=2"});
  EXPECT_DOUBLE_EQ(s.coverage_path.margin, 3.0);
  EXPECT_DOUBLE_EQ(s.coverage_path.lane_spacing, 0.0);
  EXPECT_DOUBLE_EQ(s.output.trajectory_period, 0.5);
  EXPECT_EQ(s.terrain.kind, TerrainKind::procedural);
  EXPECT_EQ(s.terrain.hills, 2);
}

TEST(ScenarioOverrides, ReplaceAWholeSequenceElement) {
  const Scenario s = load_scenario_text(
      kFull, kSource, {"targets.3.path={kind: circle, center: [20, 20], radius: 5}"});
  EXPECT_EQ(s.targets[3].path.kind, PathKind::circle);
  EXPECT_EQ(s.targets[3].path.center, Vec2(20, 20));
  EXPECT_DOUBLE_EQ(s.targets[3].path.radius, 5.0);
}

TEST(ScenarioOverrides, InvalidValueNamesTheOverride) {
  const ScenarioError e = load_error(kFull, {"uav.vmax=-1"});
  EXPECT_STREQ(e.what(),
               "scenarios/fig9.yaml: --set uav.vmax=-1: uav.vmax: expected a number in (0, "
               "10000] (m/s), got '-1'");
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.key(), "uav.vmax");
  EXPECT_EQ(e.override_text(), "uav.vmax=-1");
}

struct BadOverride {
  std::string name;
  std::vector<std::string> overrides;
  std::string culprit;   // the override that must be named
  std::string key;       // expected key()
  std::string expected;  // must appear in expected()
  std::string found;     // must appear in found()
};

std::ostream& operator<<(std::ostream& os, const BadOverride& c) { return os << c.name; }

class BadOverrides : public ::testing::TestWithParam<BadOverride> {};

TEST_P(BadOverrides, NameTheOverride) {
  const BadOverride& c = GetParam();
  const ScenarioError e = load_error(kFull, c.overrides);
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.override_text(), c.culprit);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_TRUE(contains(e.expected(), c.expected)) << "expected() = " << e.expected();
  EXPECT_TRUE(contains(e.found(), c.found)) << "found() = " << e.found();
  EXPECT_TRUE(contains(e.what(), std::string(kSource) + ": --set " + c.culprit + ":")) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, BadOverrides,
    ::testing::Values(
        BadOverride{"NoEquals", {"uav.vmax"}, "uav.vmax", "", "key=value", "uav.vmax"},
        BadOverride{"EmptyKey", {"=3"}, "=3", "", "a key before '='", "=3"},
        BadOverride{
            "EmptyKeyPart", {"uav..vmax=1"}, "uav..vmax=1", "", "no empty parts", "uav..vmax"},
        BadOverride{"IndexOutOfRange",
                    {"team.2.position=[1,1]"},
                    "team.2.position=[1,1]",
                    "team",
                    "an index below 2",
                    "2"},
        BadOverride{"IndexNotANumber",
                    {"team.first.position=[1,1]"},
                    "team.first.position=[1,1]",
                    "team",
                    "a numeric index",
                    "first"},
        BadOverride{"IntoAScalar",
                    {"uav.vmax.x=1"},
                    "uav.vmax.x=1",
                    "uav.vmax",
                    "a map or a sequence",
                    "1.5"},
        BadOverride{"ValueNotYaml",
                    {"team.0.position=[1,2"},
                    "team.0.position=[1,2",
                    "team.0.position",
                    "a YAML value",
                    "[1,2"}),
    [](const ::testing::TestParamInfo<BadOverride>& p) { return p.param.name; });

INSTANTIATE_TEST_SUITE_P(
    FailValidation, BadOverrides,
    ::testing::Values(
        BadOverride{
            "UnknownKey", {"uav.vmaxx=1"}, "uav.vmaxx=1", "uav.vmaxx", "vmax, umax", "vmaxx"},
        BadOverride{"UnknownSection", {"foo.bar=1"}, "foo.bar=1", "foo", "one of the keys", "foo"},
        BadOverride{"WrongType", {"region=100"}, "region=100", "region", "a map", "100"},
        BadOverride{"InsideASequence",
                    {"uav.vmax=0.75", "team.0.id=0"},
                    "team.0.id=0",
                    "team[0].id",
                    "a positive integer",
                    "0"},
        BadOverride{"LeadingZeroIndex",
                    {"team.01.id=0"},
                    "team.01.id=0",
                    "team[1].id",
                    "a positive integer",
                    "0"},
        BadOverride{"EmptyValue", {"uav.umax="}, "uav.umax=", "uav.umax", "a positive number", ""},
        // A valid override can break a rule that involves another key: the override is named.
        BadOverride{"RegionShrinksUnderAUav",
                    {"region.width=50"},
                    "region.width=50",
                    "team[1].position",
                    "inside the region [0, 50] x [0, 80]",
                    "[90, 70]"},
        BadOverride{"VmaxBelowATargetSpeed",
                    {"uav.vmax=0.25"},
                    "uav.vmax=0.25",
                    "targets[0].speed",
                    "below uav.vmax (0.25 m/s)",
                    "0.3"},
        BadOverride{"DurationNotAMultipleOfDt",
                    {"duration=0.25"},
                    "duration=0.25",
                    "dt",
                    "whole number of ticks",
                    "0.1"},
        BadOverride{"SingleWithTwoUavs",
                    {"algorithm=single"},
                    "algorithm=single",
                    "team",
                    "exactly one UAV",
                    "2 UAVs"},
        BadOverride{"TerrainKindDropsKeys",
                    {"terrain.kind=flat"},
                    "terrain.kind=flat",
                    "terrain.seed",
                    "one of the keys kind, z_safe",
                    "seed"},
        BadOverride{"TerrainKindNeedsAFile",
                    {"terrain={kind: flat}", "terrain.kind=grid"},
                    "terrain.kind=grid",
                    "terrain.file",
                    "required",
                    ""},
        BadOverride{"CircleGrows",
                    {"targets.2.path.radius=45"},
                    "targets.2.path.radius=45",
                    "targets[2].path",
                    "a circle that lies inside",
                    "radius 45"}),
    [](const ::testing::TestParamInfo<BadOverride>& p) { return p.param.name; });

TEST(ScenarioOverrides, ErrorInTheFileIsNotBlamedOnAnUnrelatedOverride) {
  const ScenarioError e =
      load_error(replaced(kFull, "umax: 0.3", "umax: 0"), {"uav.vmax=0.75", "team.0.id=5"});
  EXPECT_EQ(e.key(), "uav.umax");
  EXPECT_EQ(e.line(), 22);
  EXPECT_EQ(e.override_text(), "");
}

}  // namespace
}  // namespace uavcov

// ---- targets off fixed paths (issue 9) --------------------------------------------------------

namespace uavcov {
namespace {

const std::string kWalkers =
    "name: walkers\n"                                                                   // 1
    "estimation: {paths_known: false}\n"                                                // 2
    "team:\n"                                                                           // 3
    "  - {id: 1, position: [10, 10]}\n"                                                 // 4
    "roads:\n"                                                                          // 5
    "  nodes: [[10, 10], [90, 10], [50, 90]]\n"                                         // 6
    "  edges: [[0, 1], [1, 2]]\n"                                                       // 7
    "targets:\n"                                                                        // 8
    "  - {id: 1, motion: {kind: random_walk, start: [20, 30], speed_max: 0.4, turn_sigma: 0.2, leg_time: 3}}\n"  // 9
    "  - {id: 2, speed: 0.25, motion: {kind: roads, start_node: 2}}\n";                 // 10

TEST(ScenarioLoaderMotion, RandomWalkAndRoadTargetsLoad) {
  const Scenario s = load_scenario_text(kWalkers, kSource);
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[0].motion.kind, MotionKind::random_walk);
  EXPECT_EQ(s.targets[0].motion.start, Vec2(20.0, 30.0));
  EXPECT_DOUBLE_EQ(s.targets[0].motion.speed_max, 0.4);
  EXPECT_DOUBLE_EQ(s.targets[0].motion.turn_sigma, 0.2);
  EXPECT_DOUBLE_EQ(s.targets[0].motion.leg_time, 3.0);
  EXPECT_EQ(s.targets[1].motion.kind, MotionKind::roads);
  EXPECT_EQ(s.targets[1].motion.start_node, 2);
  ASSERT_EQ(s.roads.nodes.size(), 3u);
  ASSERT_EQ(s.roads.edges.size(), 2u);
  EXPECT_EQ(s.roads.edges[1], std::make_pair(1, 2));
  EXPECT_EQ(s.targets[0].path.points.size(), 0u);  // no path for a walker
}

TEST(ScenarioLoaderMotion, BadMotionFilesNameTheLineAndKey) {
  struct Case {
    std::string find, with, key;
    int line;
    std::string expected_part;
  };
  const std::vector<Case> cases = {
      {"paths_known: false", "paths_known: true", "estimation.paths_known", 2,
       "moves by random_walk"},
      {"start_node: 2}", "start_node: 3}", "targets[1].motion.start_node", 10, "below 3"},
      {"start_node: 2}", "start_node: 0}, path: {kind: loop, points: [[1, 1], [2, 1], [2, 2]]}",
       "targets[1].path", 10, "no path for a target with motion kind roads"},
      {"speed_max: 0.4", "speed_max: 1.5", "targets[0].motion.speed_max", 9, "below uav.vmax"},
      {"start: [20, 30]", "start: [120, 30]", "targets[0].motion.start", 9, "inside the region"},
      {"[1, 2]]\n", "[1, 7]]\n", "roads.edges[1]", 7, "below 3"},
      {"kind: roads,", "kind: teleport,", "targets[1].motion.kind", 10, "random_walk"},
      {"turn_sigma: 0.2", "turn_rate: 0.2", "targets[0].motion.turn_rate", 9, "turn_sigma"},
  };
  for (const Case& c : cases) {
    const ScenarioError e = load_error(replaced(kWalkers, c.find, c.with));
    EXPECT_EQ(e.key(), c.key) << c.with;
    EXPECT_EQ(e.line(), c.line) << c.with;
    EXPECT_TRUE(contains(e.expected(), c.expected_part)) << c.with << ": " << e.expected();
  }
}

TEST(ScenarioLoaderMotion, ATargetNeedsAPathOrAMotion) {
  const ScenarioError e = load_error(replaced(kMinimal, "    path: {kind: loop, points: [[1, 1], [2, 1], [2, 2]]}\n", "    speed: 0.1\n"));
  EXPECT_EQ(e.key(), "targets[0].path");
  EXPECT_TRUE(contains(e.expected(), "required"));
}

}  // namespace
}  // namespace uavcov

namespace uavcov {
namespace {

// ---- comm: the link model between UAVs ----------------------------------------------------

TEST(ScenarioLoaderComm, AbsentMeansPerfectLinksAndEverySectionLoads) {
  EXPECT_FALSE(load_scenario_text(kFull, kSource).comm.enabled);
  const Scenario s = load_scenario_text(
      kFull, kSource,
      {"comm.loss=0.25", "comm.burst.mean_length=4", "comm.burst.bad_fraction=0.2",
       "comm.burst.loss_good=0.01", "comm.burst.loss_bad=0.9", "comm.range.kind=log_distance",
       "comm.range.tx_power_dbm=15", "comm.range.reference_loss_db=35", "comm.range.exponent=2.5",
       "comm.range.shadowing_db=4", "comm.range.threshold_dbm=-85", "comm.latency.fixed_ticks=2",
       "comm.latency.jitter_ticks=3", "comm.max_age=2.5", "comm.dead_reckoning=false",
       "comm.radio=best_effort"});
  const CommSpec& c = s.comm;
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.loss, 0.25);
  EXPECT_EQ(c.burst, (BurstSpec{4.0, 0.2, 0.01, 0.9}));
  EXPECT_EQ(c.range.kind, RangeKind::log_distance);
  EXPECT_EQ(c.range.tx_power_dbm, 15.0);
  EXPECT_EQ(c.range.reference_loss_db, 35.0);
  EXPECT_EQ(c.range.exponent, 2.5);
  EXPECT_EQ(c.range.shadowing_db, 4.0);
  EXPECT_EQ(c.range.threshold_dbm, -85.0);
  EXPECT_EQ(c.latency.fixed_ticks, 2);
  EXPECT_EQ(c.latency.jitter_ticks, 3);
  EXPECT_EQ(c.max_age, 2.5);
  EXPECT_FALSE(c.dead_reckoning);
  EXPECT_EQ(c.radio, RadioDelivery::best_effort);
  const Scenario disk =
      load_scenario_text(kFull + "comm:\n  range: {kind: disk, radius: 40}\n", kSource);
  EXPECT_EQ(disk.comm.range.kind, RangeKind::disk);
  EXPECT_EQ(disk.comm.range.radius, 40.0);
  EXPECT_TRUE(load_scenario_text(kFull + "comm: {}\n", kSource).comm.enabled);
}

struct BadComm {
  std::string name;
  std::string yaml;      // the comm: section appended to kFull
  std::string key;
  std::string expected;  // must appear in expected()
  std::string found;     // must appear in found()
};

std::ostream& operator<<(std::ostream& os, const BadComm& c) { return os << c.name; }

class BadCommSection : public ::testing::TestWithParam<BadComm> {};

TEST_P(BadCommSection, OneClearErrorNamingTheKey) {
  const BadComm& c = GetParam();
  const ScenarioError e = load_error(kFull + c.yaml);
  EXPECT_EQ(e.key(), c.key);
  EXPECT_GT(e.line(), 0) << e.what();
  EXPECT_TRUE(contains(e.expected(), c.expected)) << "expected() = " << e.expected();
  EXPECT_TRUE(contains(e.found(), c.found)) << "found() = " << e.found();
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BadCommSection,
    ::testing::Values(
        BadComm{"UnknownKey", "comm: {los: 0.3}\n", "comm.los", "loss, burst, range", "los"},
        BadComm{"LossAboveOne", "comm: {loss: 1.5}\n", "comm.loss", "[0, 1]", "1.5"},
        BadComm{"LossNegative", "comm: {loss: -0.1}\n", "comm.loss", "[0, 1]", "-0.1"},
        BadComm{"BurstShorterThanATick", "comm:\n  burst: {mean_length: 0.5}\n",
                "comm.burst.mean_length", "at least 1 tick", "0.5"},
        BadComm{"BadFractionWithoutLength", "comm:\n  burst: {bad_fraction: 0.2}\n",
                "comm.burst.mean_length", "at least 1 tick", "0"},
        BadComm{"BadFractionTooLargeForTheLength",
                "comm:\n  burst: {mean_length: 1, bad_fraction: 0.6}\n", "comm.burst.bad_fraction",
                "at most L / (1 + L) = 0.5", "0.6"},
        BadComm{"BurstUnknownKey", "comm:\n  burst: {length: 3}\n", "comm.burst.length",
                "mean_length, bad_fraction", "length"},
        BadComm{"RangeUnknownKind", "comm:\n  range: {kind: cone}\n", "comm.range.kind",
                "none | disk | log_distance", "cone"},
        BadComm{"DiskWithoutRadius", "comm:\n  range: {kind: disk}\n", "comm.range.radius",
                "required", ""},
        BadComm{"DiskRejectsPowerKeys", "comm:\n  range: {kind: disk, radius: 5, exponent: 2}\n",
                "comm.range.exponent", "kind, radius", "exponent"},
        BadComm{"LatencyFractional", "comm:\n  latency: {fixed_ticks: 1.5}\n",
                "comm.latency.fixed_ticks", "whole number of ticks", "1.5"},
        BadComm{"MaxAgeZero", "comm: {max_age: 0}\n", "comm.max_age", "a positive number", "0"},
        BadComm{"RadioUnknown", "comm: {radio: tcp}\n", "comm.radio", "reliable | best_effort",
                "tcp"},
        BadComm{"DeadReckoningNotABoolean", "comm: {dead_reckoning: yes}\n",
                "comm.dead_reckoning", "true or false", "yes"}),
    [](const ::testing::TestParamInfo<BadComm>& p) { return p.param.name; });

}  // namespace
}  // namespace uavcov
