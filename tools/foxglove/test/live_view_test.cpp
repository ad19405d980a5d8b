// What the live view publishes for a tick: the scene (UAVs, footprints, targets, cells), tau,
// the targets' ages and the links, checked against hand-derived values; and the Voronoi cells.
#include "live_view.hpp"

#include "terrain.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace uavcov::foxglove {
namespace {

using json = nlohmann::json;

// Keeps what would go to the clients.
class Kept final : public Publisher {
 public:
  void publish(std::uint32_t channel, std::uint64_t ns, std::string payload) override {
    messages.push_back({channel, ns, json::parse(payload)});
  }
  void broadcast_time(std::uint64_t ns) override { times.push_back(ns); }
  struct Message {
    std::uint32_t channel;
    std::uint64_t ns;
    json body;
  };
  std::vector<Message> messages;
  std::vector<std::uint64_t> times;
  const json& last(std::uint32_t channel) const {
    for (auto it = messages.rbegin(); it != messages.rend(); ++it) {
      if (it->channel == channel) return it->body;
    }
    throw std::runtime_error("nothing on channel " + std::to_string(channel));
  }
};

const json& entity(const json& scene, const std::string& id) {
  for (const json& e : scene["entities"]) {
    if (e["id"] == id) return e;
  }
  throw std::runtime_error("no entity " + id);
}

bool near(const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-9; }

bool has_vertex(const std::vector<Vec2>& cell, const Vec2& v) {
  return std::any_of(cell.begin(), cell.end(), [&](const Vec2& p) { return near(p, v); });
}

TEST(VoronoiCell, TwoSitesSplitTheRegionAtTheBisector) {
  // Sites (25, 50) and (75, 50) in the 100 m square: the bisector is x = 50.
  const std::vector<Vec2> sites = {{25, 50}, {75, 50}};
  const auto left = voronoi_cell(sites, 0, 100, 100);
  ASSERT_EQ(left.size(), 4u);
  for (const Vec2& v : {Vec2(0, 0), Vec2(50, 0), Vec2(50, 100), Vec2(0, 100)}) {
    EXPECT_TRUE(has_vertex(left, v)) << v.transpose();
  }
  const auto right = voronoi_cell(sites, 1, 100, 100);
  for (const Vec2& v : {Vec2(50, 0), Vec2(100, 0), Vec2(100, 100), Vec2(50, 100)}) {
    EXPECT_TRUE(has_vertex(right, v)) << v.transpose();
  }
}

TEST(VoronoiCell, ThreeSitesMeetAtTheCircumcentre) {
  // (20, 20), (80, 20), (20, 80): the bisectors x = 50 and y = 50 meet at (50, 50), the corner
  // (0, 0) belongs to the first, and its cell is the square [0, 50]^2 minus nothing else.
  const std::vector<Vec2> sites = {{20, 20}, {80, 20}, {20, 80}};
  const auto first = voronoi_cell(sites, 0, 100, 100);
  ASSERT_EQ(first.size(), 4u);
  for (const Vec2& v : {Vec2(0, 0), Vec2(50, 0), Vec2(50, 50), Vec2(0, 50)}) {
    EXPECT_TRUE(has_vertex(first, v)) << v.transpose();
  }
  // The third keeps the part above y = 50 left of the bisector of (80, 20)-(20, 80): y = x.
  const auto third = voronoi_cell(sites, 2, 100, 100);
  for (const Vec2& v : {Vec2(0, 50), Vec2(50, 50), Vec2(100, 100), Vec2(0, 100)}) {
    EXPECT_TRUE(has_vertex(third, v)) << v.transpose();
  }
  // One site alone has the whole region; two at one place share one cell.
  EXPECT_EQ(voronoi_cell({{10, 10}}, 0, 100, 100).size(), 4u);
  const auto shared = voronoi_cell({{10, 10}, {10, 10}}, 1, 100, 100);
  EXPECT_TRUE(has_vertex(shared, Vec2(100, 100)));
}

// A mission of two UAVs and two stationary targets on flat ground (Z = 20 m, alpha = pi/2, so
// the footprint's radius is 20 m).
struct Fixture {
  Fixture() {
    Scenario s = test::paper_scenario(Algorithm::voronoi);
    s.uavs = {test::uav_at(1, {20, 50}), test::uav_at(2, {80, 50}, kPi / 2)};
    s.targets = {test::stationary_target(1, {30, 50}), test::stationary_target(2, {50, 90})};
    mission.mission_id = "m1";
    mission.mission.scenario = s;
    terrain.mission_id = "m1";
    terrain.terrain = std::make_shared<FlatTerrain>();
  }
  // Tick k: the UAVs where the scenario put them, the targets where their paths start.
  void tick(LiveView& view, Tick k, bool finished = false) {
    const Scenario& s = mission.mission.scenario;
    ClockSample clock;
    clock.mission_id = "m1";
    clock.tick = k;
    clock.time = s.time_of(k);
    clock.finished = finished;
    for (const UavSpec& u : s.uavs) {
      UavState st;
      st.uav = u.id;
      st.tick = k;
      st.position = u.position;
      st.heading = {std::cos(u.heading), std::sin(u.heading)};
      st.pursuit = u.id == 1 ? 2 : 0;
      clock.states.push_back(st);
    }
    TruthSample truth;
    truth.mission_id = "m1";
    truth.tick = k;
    for (const TargetSpec& t : s.targets) {
      TargetTruth tt;
      tt.target = t.id;
      tt.tick = k;
      tt.position = Vec3(t.path.points[0].x(), t.path.points[0].y(), 0.0);
      truth.targets.push_back(tt);
    }
    topics["clock"] = {k + 1, k + 1, 0};
    topics["uav_state/uav2"] = {k + 1, k / 2, 0};
    topics["team_belief"] = {0, 3, 0};  // nothing expected yet: not a link to plot
    view.on_tick({mission, terrain, clock, truth, 12.5, topics});
  }
  MissionSample mission;
  TerrainSample terrain;
  std::map<std::string, TopicAccount> topics;
};

TEST(LiveView, SceneShowsUavsFootprintsTargetsAndCells) {
  // GIVEN a view that publishes every tick
  Fixture f;
  Kept kept;
  LiveView view(kept, {0.0});
  // WHEN ticks 0 to 10 are recorded (t = 1 s at the last)
  for (Tick k = 0; k <= 10; ++k) f.tick(view, k);
  EXPECT_EQ(view.updates(), 11u);
  EXPECT_EQ(kept.times.back(), 1000000000u);
  const json& scene = kept.last(kSceneChannel);

  // THEN UAV 1's arrow is at its position, at the camera's altitude, heading along +x
  const json& uav = entity(scene, "uav/1");
  const json& arrow = uav["arrows"][0]["pose"];
  EXPECT_DOUBLE_EQ(arrow["position"]["x"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(arrow["position"]["y"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(arrow["position"]["z"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(arrow["orientation"]["w"].get<double>(), 1.0);
  // AND UAV 2 heads along +y: a quarter turn about z
  const json& q = entity(scene, "uav/2")["arrows"][0]["pose"]["orientation"];
  EXPECT_NEAR(q["z"].get<double>(), std::sin(kPi / 4), 1e-12);
  // AND its footprint is a loop of radius (Z - 0) tan(pi / 4) = 20 m around it on the ground
  const json& footprint = uav["lines"][0];
  EXPECT_EQ(footprint["type"], 1);
  for (const json& p : footprint["points"]) {
    EXPECT_NEAR(std::hypot(p["x"].get<double>() - 20.0, p["y"].get<double>() - 50.0), 20.0, 1e-9);
  }
  // AND its pursuit line ends at target 2
  const json& pursuit = uav["lines"][1]["points"][1];
  EXPECT_DOUBLE_EQ(pursuit["x"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(pursuit["y"].get<double>(), 90.0);
  // AND target 1, 10 m from UAV 1, is covered (green); target 2, 50 m from both, is not
  EXPECT_GT(entity(scene, "target/1")["spheres"][0]["color"]["g"].get<double>(), 0.5);
  EXPECT_GT(entity(scene, "target/2")["spheres"][0]["color"]["r"].get<double>(), 0.5);
  // AND the cells split the square at x = 50
  const json& cell = entity(scene, "partition/1")["lines"][0]["points"];
  for (const json& p : cell) EXPECT_LE(p["x"].get<double>(), 50.0 + 1e-9);
  EXPECT_EQ(cell.size(), 4u);

  // AND the ages: 0 for the covered target, 1 s (since observation began) for the other
  const json& ages = kept.last(kTargetAgeChannel);
  EXPECT_DOUBLE_EQ(ages["time_s"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(ages["targets"][0]["age_s"].get<double>(), 0.0);
  EXPECT_TRUE(ages["targets"][0]["covered"].get<bool>());
  EXPECT_DOUBLE_EQ(ages["targets"][1]["age_s"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(ages["max_age_s"].get<double>(), 1.0);
  // AND tau as the monitor counts it
  EXPECT_DOUBLE_EQ(kept.last(kTauChannel)["tau_so_far_s"].get<double>(), 12.5);
  // AND the links with something expected: clock 11/11, UAV 2's states 5 of 11
  const json& links = kept.last(kLinksChannel)["links"];
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0]["topic"], "clock");
  EXPECT_DOUBLE_EQ(links[0]["delivery"].get<double>(), 1.0);
  EXPECT_EQ(links[1]["from"], "uav 2");
  EXPECT_NEAR(links[1]["delivery"].get<double>(), 5.0 / 11.0, 1e-12);
}

TEST(LiveView, ThrottlesButAlwaysSendsTheLastTick) {
  // GIVEN a view that sends at most one update an hour
  Fixture f;
  Kept kept;
  LiveView view(kept, {3600.0});
  // WHEN 50 ticks pass and the last says the mission is over
  for (Tick k = 0; k < 50; ++k) f.tick(view, k, k == 49);
  // THEN the first and the last were sent, stamped with their simulated times
  EXPECT_EQ(view.updates(), 2u);
  ASSERT_EQ(kept.times.size(), 2u);
  EXPECT_EQ(kept.times[0], 0u);
  EXPECT_EQ(kept.times[1], 4900000000u);
  // AND the ages were kept up over the ticks not sent: target 2 was never covered since t = 0
  EXPECT_NEAR(kept.last(kTargetAgeChannel)["targets"][1]["age_s"].get<double>(), 4.9, 1e-9);
}

TEST(LiveView, RolloutShowsItsPartition) {
  // GIVEN the rollout planner: each target is linked to the UAV of its part
  Fixture f;
  f.mission.mission.scenario.algorithm = Algorithm::rollout;
  Kept kept;
  LiveView view(kept, {0.0});
  f.tick(view, 0);
  const json& scene = kept.last(kSceneChannel);
  // THEN every target appears in exactly one UAV's partition lines (pairs UAV -> target)
  int ends = 0;
  for (const char* id : {"partition/1", "partition/2"}) {
    const json& lines = entity(scene, id)["lines"];
    if (lines.empty()) continue;
    EXPECT_EQ(lines[0]["type"], 2);
    ends += static_cast<int>(lines[0]["points"].size()) / 2;
  }
  EXPECT_EQ(ends, 2);
}

}  // namespace
}  // namespace uavcov::foxglove
