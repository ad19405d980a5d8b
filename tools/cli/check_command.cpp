// uavcov check: validates a scenario and prints the paper's analysis for it.
#include "camera.hpp"
#include "commands.hpp"
#include "grid_terrain.hpp"
#include "paper_analysis.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "terrain_factory.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

namespace {

const char* verdict(bool holds) { return holds ? "holds" : "FAILS"; }

}  // namespace

int check_command(const std::vector<std::string>& args) {
  ScenarioOptions scenario_options;
  po::options_description options("uavcov check [SCENARIO] [options]");
  options.add_options()("help,h", "show this help");
  add_scenario_options(options, scenario_options);
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options;
    return kExitOk;
  }
  try {
    const Scenario s = load_with_options(scenario_options);
    const auto terrain = make_terrain(s);
    const double R = footprint_radius(s.camera);
    const double L = farthest_path_length(s.region);
    const double eps = s.estimation.speed_error;
    const int M = static_cast<int>(s.targets.size());
    const int N = static_cast<int>(s.uavs.size());
    char line[256];
    std::cout << s.name << " (" << s.source_path << "): " << N << " UAV(s), " << M
              << " targets, algorithm " << to_string(s.algorithm) << ", " << s.duration
              << " s at dt " << s.dt << " s\n";
    std::snprintf(line, sizeof line, "  R = Z tan(alpha/2) = %.2f m   (Z = %.1f m, alpha = %.1f deg)\n",
                  R, s.camera.altitude, rad_to_deg(s.camera.fov));
    std::cout << line;
    std::snprintf(line, sizeof line, "  L (path joining the farthest points of Q) = %.2f m\n", L);
    std::cout << line;
    const double tau_limit = max_revisit_for_condition_8(R, eps);
    if (std::isinf(tau_limit)) {
      std::cout << "  (8)  eps tau <= R: holds for any tau (eps = 0)\n";
    } else {
      std::snprintf(line, sizeof line, "  (8)  eps tau <= R: holds while tau <= %.1f s\n", tau_limit);
      std::cout << line;
    }
    const double m_max = max_targets_one_uav(R, s.uav.vmax, eps, L);
    std::snprintf(line, sizeof line, "  (17) one UAV surveys M <= %.2f targets (M = %d: %s)\n", m_max,
                  M, M <= m_max ? "within the bound" : "beyond the conservative bound");
    std::cout << line;
    if (const auto n_min = min_team_size(M, R, s.uav.vmax, eps, L)) {
      std::snprintf(line, sizeof line, "  (19) N >= %.2f UAVs (N = %d: %s)\n", *n_min, N,
                    N >= *n_min ? "within the bound" : "below the conservative bound");
    } else {
      std::snprintf(line, sizeof line, "  (19) no N satisfies it: R Vmax <= eps L\n");
    }
    std::cout << line;
    const TerrainConditions c = terrain_conditions(s, *terrain);
    if (const auto* grid = dynamic_cast<const GridTerrain*>(terrain.get())) {
      std::snprintf(line, sizeof line,
                    "  terrain: %s, %d x %d nodes of %.3g m from (%.2f, %.2f) m\n",
                    to_string(s.terrain.kind), grid->columns(), grid->rows(), grid->cell(),
                    grid->origin().x(), grid->origin().y());
    } else {
      std::snprintf(line, sizeof line, "  terrain: %s\n", to_string(s.terrain.kind));
    }
    std::cout << line;
    std::snprintf(line, sizeof line, "  (21) Z >= Zmax + Zsafe: %.2f >= %.2f + %.2f m: %s%s\n",
                  s.camera.altitude, c.z_max, s.terrain.z_safe, verdict(c.condition_21),
                  c.condition_21 ? "" : " (run and sim refuse to fly)");
    std::cout << line;
    std::snprintf(line, sizeof line, "  (22) alpha0 < (pi - alpha)/2: %.2f deg < %.2f deg: %s%s\n",
                  rad_to_deg(c.alpha0), rad_to_deg(c.alpha0_limit), verdict(c.condition_22),
                  c.condition_22 ? ""
                                 : " (the mission runs; the report counts occluded moments)");
    std::cout << line;
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov check: " << e.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace uavcov::tools
