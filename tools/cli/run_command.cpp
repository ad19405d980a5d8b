// uavcov run: the distributed runtime in one command. Plans the monitor, one UAV per team member
// and the world as child processes over Fast DDS, has the launcher run them, and prints the
// summary from the monitor's report.
#include "bus_options.hpp"
#include "certificates.hpp"
#include "checked_options.hpp"
#include "commands.hpp"
#include "launcher.hpp"
#include "node_shell.hpp"
#include "report_plots.hpp"
#include "report_reader.hpp"
#include "resources.hpp"
#include "run_summary.hpp"
#include "scenario_loader.hpp"
#include "scenario_options.hpp"
#include "terrain_factory.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace po = boost::program_options;

namespace uavcov::tools {

namespace {

// The folder holding uavcov-world, uavcov-uav and uavcov-monitor: the launcher's own, unless
// UAVCOV_BIN_DIR says otherwise (tests point it at fake children).
std::filesystem::path sibling_folder() {
  if (const char* dir = std::getenv("UAVCOV_BIN_DIR"); dir != nullptr && *dir != '\0') return dir;
  return executable_folder();
}

// What the command line asks for.
struct RunRequest {
  ScenarioOptions scenario;
  std::string out;
  std::string mode;
  std::string rate;  // kept as typed: the world parses it
  std::string barrier_timeout;  // likewise
  std::optional<std::filesystem::path> discovery_server;  // --discovery-server alone: fastdds to start
  double timeout_s = 0;
  bool quiet = false;
  bool verbose = false;
  std::string dds_log;  // empty: the children's default
  bool no_plots = false;
  bool strict = false;  // a UAV's or the monitor's death stops the run
  wire::BusCommandLine bus;
  bool secure = false;
  std::string certs;  // --secure: where the certificates are made or reused
  std::string record;    // the monitor's recording, passed on
  std::string foxglove;  // the monitor's live view: port, and address
  std::string foxglove_address;
};

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// The processes to start, in order: the monitor first, so that it sees every tick, and the
// world last, because it waits for the others.
std::vector<ChildSpec> make_plan(const RunRequest& request, const Scenario& scenario,
                                 const std::filesystem::path& bin) {
  std::vector<std::string> bus = wire::bus_arguments(request.bus);
  // Log options go to every node process, like the bus options.
  if (request.verbose) bus.push_back("--verbose");
  if (!request.dds_log.empty()) append(bus, {"--dds-log", request.dds_log});
  std::vector<ChildSpec> plan;
  if (request.discovery_server) {
    const auto [host, port] = wire::parse_host_port(request.bus.discovery_server);
    plan.push_back({Role::server, "discovery server", *request.discovery_server,
                    {"discovery", "-i", "0", "-l", host, "-p", std::to_string(port)}});
  }
  // The summary is ours to print, on stdout, once.
  std::vector<std::string> monitor_args = {"--out", request.out, "--no-summary"};
  if (!request.record.empty()) append(monitor_args, {"--record", request.record});
  if (!request.foxglove.empty()) append(monitor_args, {"--foxglove", request.foxglove});
  if (!request.foxglove_address.empty()) {
    append(monitor_args, {"--foxglove-address", request.foxglove_address});
  }
  append(monitor_args, bus);
  // A monitor started again takes participant ids past every role's of this team.
  int past_the_team = 2;  // the monitor's own is 1
  for (const UavSpec& uav : scenario.uavs) past_the_team = std::max(past_the_team, uav.id + 2);
  plan.push_back({Role::monitor, "monitor", bin / "uavcov-monitor", monitor_args, past_the_team});
  for (const UavSpec& uav : scenario.uavs) {
    // The roster's ids are unique, so the UAVs skip the duplicate-id check; in lockstep that
    // also spares them the teammates' reader that makes every UAV discover every other.
    std::vector<std::string> uav_args = {"--id", std::to_string(uav.id), "--id-check", "0"};
    append(uav_args, bus);
    plan.push_back({Role::uav, "uav " + std::to_string(uav.id), bin / "uavcov-uav", uav_args});
  }
  // The world loads the scenario itself, from the same file with the same options.
  std::vector<std::string> world_args;
  if (!request.scenario.file.empty()) world_args.push_back(request.scenario.file);
  if (request.scenario.seed) append(world_args, {"--seed", std::to_string(*request.scenario.seed)});
  for (const std::string& o : request.scenario.overrides) append(world_args, {"--set", o});
  if (!request.mode.empty()) append(world_args, {"--mode", request.mode});
  if (!request.rate.empty()) append(world_args, {"--rate", request.rate});
  if (!request.barrier_timeout.empty()) {
    append(world_args, {"--barrier-timeout", request.barrier_timeout});
  }
  append(world_args, bus);
  plan.push_back({Role::world, "world", bin / "uavcov-world", world_args});
  return plan;
}

// @throws ScenarioError
Scenario load_scenario(const ScenarioOptions& options) {
  return load_with_options(options);
}

// Parses and checks the command line. Returns an exit code when there is nothing to run (help,
// or bad usage, already reported).
std::optional<int> parse_request(const std::vector<std::string>& args, RunRequest& r) {
  po::options_description options("uavcov run [SCENARIO] [options]");
  options.add_options()("help,h", "show this help");
  add_scenario_options(options, r.scenario);
  options.add_options()
      ("out", po::value(&r.out), "report folder, written by the monitor "
                                 "(default: runs/<scenario>-seed<N>)")
      ("mode", po::value(&r.mode),
       "lockstep (deterministic, as fast as the machine allows) or realtime (paced by the wall "
       "clock); the world's default if unset")
      ("rate", po::value(&r.rate), "real-time factor for --mode realtime (2: twice real time)")
      ("barrier-timeout", po::value(&r.barrier_timeout),
       "lockstep: seconds a tick waits for a silent UAV (the world's default if unset)")
      ("timeout",
       po::value(&r.timeout_s)->default_value(0)->notifier(
           options::seconds_at_least_zero("--timeout")),
       "stop everything and fail if the run has not ended after this many seconds (0: no limit)")
      ("quiet,q", po::bool_switch(&r.quiet), "print only errors and the summary")
      ("strict", po::bool_switch(&r.strict),
       "a UAV or the monitor that dies during the mission stops the run (exit 1); without it the "
       "team flies on without that UAV (exit 3), and a dead monitor is started again (exit 5 if "
       "its report lacks ticks)")
      ("verbose,v", po::bool_switch(&r.verbose),
       "every process prints its debug lines too (uavcov-world --help: --verbose)")
      ("dds-log", po::value(&r.dds_log),
       "Fast DDS's own log level in every process: off, error (default), warning or info")
      ("no-plots", po::bool_switch(&r.no_plots),
       "do not draw snapshots.{png,svg} after the run (uavcov report DIR draws them later)")
      ("secure", po::bool_switch(&r.secure),
       "DDS Security: make or reuse the team's certificates (see --certs) and pass --security "
       "to every process")
      ("certs", po::value(&r.certs), "--secure: certificate folder (default: <out>/certs)")
      ("record", po::value(&r.record),
       "the monitor records every sample it reads into this MCAP file (uavcov replay FILE, or "
       "open it in Foxglove)")
      ("foxglove", po::value(&r.foxglove),
       "the monitor serves a live view on this port (Foxglove WebSocket protocol)")
      ("foxglove-address", po::value(&r.foxglove_address),
       "--foxglove: the address to listen on (the monitor's default: 127.0.0.1)");
  po::options_description bus_options("bus options, passed to every process unchanged");
  wire::add_bus_options(bus_options, r.bus, true);
  options.add(bus_options);
  bool help = false;
  if (!parse_command_line(args, options, "scenario", &help)) return kExitUsage;
  if (help) {
    std::cout << options << R"(
Starts uavcov-monitor, one uavcov-uav per UAV of the scenario's team and uavcov-world (no
SCENARIO: the embedded figure 9 mission) as separate processes talking over Fast DDS, after
'fastdds shm clean' when it is on PATH. Their output is shown prefixed with [world], [uav N] and
[monitor] on stderr; the summary goes to stdout. The executables are looked for beside uavcov,
or in $UAVCOV_BIN_DIR.

When the mission has ended, the monitor's report folder gets its plots (snapshots.png, .svg)
and a report.html that shows them, unless --no-plots.
Ctrl-C stops every process cleanly (the monitor writes the report of what it saw). A process
that fails stops the run, and its last lines of stderr are shown. Two exceptions (--strict
stops the run instead): a UAV that dies during the mission leaves the team, which flies on
without it, and the report names it; a monitor that dies during the mission is started again
with the same --out (at most 3 times), and merges the statistics the dead one checkpointed.
Exit status: 0 done, 1 a process failed or the mission was cut short, 2 bad usage or scenario,
3 the mission flew to its end but a UAV was lost during it, 5 the monitor was restarted and its
report lacks some ticks (it says which), 130/143 interrupted.
)";
    return kExitOk;
  }
  if (!r.mode.empty() && r.mode != "lockstep" && r.mode != "realtime") {
    std::cerr << "uavcov run: --mode must be lockstep or realtime, got '" << r.mode << "'\n";
    return kExitUsage;
  }
  if (!r.rate.empty() && !options::is_positive_number(r.rate)) {
    std::cerr << "uavcov run: --rate must be a positive number, got '" << r.rate << "'\n";
    return kExitUsage;
  }
  if (r.quiet && r.verbose) {
    std::cerr << "uavcov run: give --quiet or --verbose, not both\n";
    return kExitUsage;
  }
  if (!r.dds_log.empty() && !shell::is_dds_log_level(r.dds_log)) {
    std::cerr << "uavcov run: --dds-log must be off, error, warning or info, got '" << r.dds_log
              << "'\n";
    return kExitUsage;
  }
  if (!r.barrier_timeout.empty() && !options::is_positive_number(r.barrier_timeout)) {
    std::cerr << "uavcov run: --barrier-timeout must be a positive number of seconds, got '"
              << r.barrier_timeout << "'\n";
    return kExitUsage;
  }
  if (r.secure && !r.bus.security_dir.empty()) {
    std::cerr << "uavcov run: give --secure (certificates made or reused) or --security DIR "
                 "(ready-made ones), not both\n";
    return kExitUsage;
  }
  if (!r.certs.empty() && !r.secure) {
    std::cerr << "uavcov run: --certs needs --secure\n";
    return kExitUsage;
  }
  if (r.bus.discovery_server == wire::kStartDiscoveryServer) {
    r.discovery_server = find_on_path("fastdds");
    if (!r.discovery_server) {
      std::cerr << "uavcov run: --discovery-server without HOST:PORT starts 'fastdds discovery', "
                   "but fastdds is not on PATH (Debian: apt install fastdds-tools)\n";
      return kExitUsage;
    }
    r.bus.discovery_server = "127.0.0.1:11811";
  }
  try {
    wire::to_bus_options(r.bus, "launcher", "uavcov run");  // the children would refuse it later
  } catch (const std::invalid_argument& e) {
    std::cerr << "uavcov run: " << e.what() << "\n";
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  RunRequest request;
  if (const auto done = parse_request(args, request)) return *done;

  // The scenario is the launcher's to check: a bad file must stop the run before any process
  // starts, and it says which UAVs to start and where the report goes.
  Scenario scenario;
  try {
    scenario = load_scenario(request.scenario);
    // Also the terrain's: an unreadable elevation file or an altitude below (21) stops the run
    // here, before any process starts.
    make_flight_terrain(scenario);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "uavcov run: " << e.what() << "\n";
    return kExitFailure;
  }
  if (request.out.empty()) {
    request.out = "runs/" + scenario.name + "-seed" + std::to_string(scenario.seed);
  }
  if (request.secure) {
    // Every identity must be good before anything starts: a child refused by DDS Security
    // would otherwise fail the run halfway through discovery. (A ready-made --security DIR is
    // passed on unchanged like every bus option; each child checks its own files.)
    std::vector<int> ids;
    for (const UavSpec& uav : scenario.uavs) ids.push_back(uav.id);
    const std::vector<std::string> identities = team_identities(ids);
    try {
      if (request.certs.empty()) request.certs = request.out + "/certs";
      const CertificateReport made = ensure_certificates(request.certs, identities, false);
      if (!request.quiet && !made.created.empty()) {
        std::cerr << "uavcov run: made certificates for " << made.created.size()
                  << " identities in " << request.certs << "\n";
      }
      request.bus.security_dir = request.certs;
    } catch (const std::exception& e) {
      std::cerr << "uavcov run: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  const std::vector<ChildSpec> plan = make_plan(request, scenario, sibling_folder());
  for (const ChildSpec& spec : plan) {
    if (::access(spec.program.c_str(), X_OK) != 0) {
      std::cerr << "uavcov run: cannot run " << spec.program.string() << ": "
                << std::strerror(errno)
                << " (build it, or point UAVCOV_BIN_DIR at the folder that holds uavcov-world, "
                   "uavcov-uav and uavcov-monitor)\n";
      return kExitFailure;
    }
  }

  try {
    Console console(request.quiet);
    SignalChannel signals;
    Launcher launcher(console, signals, report_summary);
    launcher.set_strict(request.strict);
    std::string ids;
    for (const UavSpec& uav : scenario.uavs) {
      ids += (ids.empty() ? "" : ", ") + std::to_string(uav.id);
    }
    console.note("uavcov run: " + scenario.name + " (seed " + std::to_string(scenario.seed) +
                 "), UAVs " + ids + ", report in " + request.out);
    // A process that crashed earlier leaves shared-memory segments that confuse the next run.
    if (const auto fastdds = find_on_path("fastdds")) launcher.clean_shared_memory(*fastdds);
    std::optional<Launcher::Clock::duration> limit;
    if (request.timeout_s > 0) {
      limit = std::chrono::duration_cast<Launcher::Clock::duration>(
          std::chrono::duration<double>(request.timeout_s));
    }
    const int status = launcher.run(plan, request.out, limit);
    if ((status != kExitOk && status != kExitUavLost && status != kExitStatisticsLost) ||
        request.no_plots) {
      return status;
    }
    // The monitor wrote the report folder; the plots are the front door's, as for `uavcov sim`.
    const MissionReport report = read_report_folder(request.out);
    return plot_report_folder(request.out, report, "uavcov run") ? status : kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "uavcov run: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace uavcov::tools
