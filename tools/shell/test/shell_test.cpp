// The log's lines (ROS 2's console format: severity, wall-clock stamp, name), the checks of
// --quiet, --verbose and --dds-log, what --version prints, and the participant id each
// process's bus options start from.
#include "bus_options.hpp"
#include "node_shell.hpp"
#include "version.hpp"

#include <boost/program_options.hpp>
#include <gtest/gtest.h>

#include <fastrtps/config.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace uavcov::shell {
namespace {

TEST(LogLine, SeverityStampNameText) {
  EXPECT_EQ(log_line(nodes::Level::info, 1734533112'123456789, "world", "flying 5000 ticks"),
            "[INFO] [1734533112.123456789] [world]: flying 5000 ticks");
  EXPECT_EQ(log_line(nodes::Level::warning, 5'000000007, "uav 2", "x"),
            "[WARN] [5.000000007] [uav 2]: x");
  EXPECT_EQ(log_line(nodes::Level::error, 0, "monitor", "y"), "[ERROR] [0.000000000] [monitor]: y");
  EXPECT_EQ(log_line(nodes::Level::debug, 1'000000000, "m", "z"), "[DEBUG] [1.000000000] [m]: z");
  // Progress is information, as ROS 2 knows it.
  EXPECT_EQ(log_line(nodes::Level::progress, 1'000000000, "m", "t"), "[INFO] [1.000000000] [m]: t");
}

ShellOptions parse(std::vector<const char*> args) {
  ShellOptions shell;
  boost::program_options::options_description options;
  add_shell_options(options, shell);
  args.insert(args.begin(), "test");
  boost::program_options::variables_map vm;
  boost::program_options::store(
      boost::program_options::parse_command_line(static_cast<int>(args.size()), args.data(),
                                                 options),
      vm);
  boost::program_options::notify(vm);
  return shell;
}

TEST(ShellOptions, VerboseAndDdsLogParse) {
  const ShellOptions plain = parse({});
  EXPECT_FALSE(plain.log.verbose);
  EXPECT_EQ(plain.log.dds_log, "error");
  EXPECT_EQ(plain.bus.domain, wire::kDefaultDomain);
  const ShellOptions verbose = parse({"--verbose", "--dds-log", "warning", "--ros2-names"});
  EXPECT_TRUE(verbose.log.verbose);
  EXPECT_EQ(verbose.log.dds_log, "warning");
  EXPECT_TRUE(verbose.bus.ros2_names);
  EXPECT_NO_THROW(check_shell_options(verbose));
}

TEST(ShellOptions, QuietWithVerboseIsRefused) {
  EXPECT_THROW(check_shell_options(parse({"-q", "-v"})), boost::program_options::error);
}

TEST(ShellOptions, UnknownDdsLogLevelIsRefused) {
  EXPECT_THROW(check_shell_options(parse({"--dds-log", "loud"})), boost::program_options::error);
  for (const char* level : {"off", "error", "warning", "info"}) {
    EXPECT_TRUE(is_dds_log_level(level)) << level;
  }
  EXPECT_FALSE(is_dds_log_level(""));
}

// Each process of a team starts on ports of its own: Fast DDS tries at most 100 taken pairs
// before it gives a participant none, which left the 101st process of a host unreachable.
TEST(BusOptions, TeamProcessesStartOnParticipantIdsOfTheirOwn) {
  const wire::BusCommandLine cli;
  EXPECT_EQ(wire::to_bus_options(cli, "world", "uavcov-world").participant_id, 0);
  EXPECT_EQ(wire::to_bus_options(cli, "monitor", "uavcov-monitor").participant_id, 1);
  EXPECT_EQ(wire::to_bus_options(cli, "uav1", "uavcov-uav").participant_id, 2);
  EXPECT_EQ(wire::to_bus_options(cli, "uav128", "uavcov-uav").participant_id, 129);
  EXPECT_EQ(wire::participant_id_of("uav" + std::to_string(wire::kHintedUavs)),
            wire::kHintedUavs + 1);
  for (const char* other : {"uav0", "uav", "uav12x", "uav-3", "intruder"}) {
    EXPECT_EQ(wire::participant_id_of(other), -1) << other;
  }
  EXPECT_EQ(wire::participant_id_of("uav" + std::to_string(wire::kHintedUavs + 1)), -1);
  // --participant-id (a monitor that `uavcov run` starts again) overrides the role's.
  wire::BusCommandLine chosen;
  chosen.participant_id = 7;
  EXPECT_EQ(wire::to_bus_options(chosen, "monitor", "uavcov-monitor").participant_id, 7);
  chosen.domain = 232;  // 7400 + 250 * 232 + 10 + 2 * 62 + 1 = 65535, the last port
  chosen.participant_id = 62;
  EXPECT_EQ(wire::to_bus_options(chosen, "monitor", "uavcov-monitor").participant_id, 62);
  chosen.participant_id = 63;  // Fast DDS would exit on its port: refused with a message
  EXPECT_THROW(wire::to_bus_options(chosen, "monitor", "uavcov-monitor"), std::invalid_argument);
  // A negative id is refused on the command line, not taken for "the role's".
  boost::program_options::options_description options;
  wire::BusCommandLine given;
  wire::add_bus_options(options, given);
  const char* argv[] = {"uavcov-monitor", "--participant-id", "-3"};
  boost::program_options::variables_map vm;
  boost::program_options::store(boost::program_options::parse_command_line(3, argv, options), vm);
  EXPECT_THROW(boost::program_options::notify(vm), boost::program_options::validation_error);
}

// A killed process leaves its shared-memory port segments behind; the process that replaces it
// (a restarted monitor, a UAV started again by hand) must not reopen them (participant.hpp).
TEST(BusOptions, AReplacedProcessStartsPastThePortsAKilledOneLeft) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavcov-shm-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const eprosima::fastrtps::rtps::PortParameters port;  // 7400 + 250 d + 10 + 2 id (+ 1)
  const auto leave = [&](std::uint32_t p) {
    std::ofstream(dir / ("fastrtps_port" + std::to_string(p)));
  };
  constexpr std::uint32_t domain = 73;
  const std::uint32_t id0 = 7400 + 250 * domain + 10;
  EXPECT_EQ(wire::participant_id_clear_of_segments(1, domain, port, dir.string()), 1);
  leave(id0 + 2);  // id 1's metatraffic port
  EXPECT_EQ(wire::participant_id_clear_of_segments(1, domain, port, dir.string()), 2);
  leave(id0 + 5);  // id 2's user port
  EXPECT_EQ(wire::participant_id_clear_of_segments(1, domain, port, dir.string()), 3);
  EXPECT_EQ(wire::participant_id_clear_of_segments(0, domain, port, dir.string()), 0);
  // Another domain's ports are not these.
  EXPECT_EQ(wire::participant_id_clear_of_segments(1, domain + 1, port, dir.string()), 1);
  // Past the last port number there is nothing to choose: the hint stays, Fast DDS decides.
  EXPECT_EQ(wire::participant_id_clear_of_segments(200, 232, port, dir.string()), 200);
  std::filesystem::remove_all(dir);
}

TEST(Version, NamesProgramVersionAndFastDds) {
  const std::string text = version_text("uavcov-world");
  EXPECT_TRUE(std::regex_match(text, std::regex(R"(uavcov-world \d+\.\d+\.\d+( \(git [^)]+\))?, Fast DDS .+)")))
      << text;
  EXPECT_NE(text.find(std::string("Fast DDS ") + FASTRTPS_VERSION_STR), std::string::npos) << text;
}

}  // namespace
}  // namespace uavcov::shell
