#pragma once
// Options every command that loads a scenario shares: the file, --seed and --set overrides.
#include "scenario.hpp"

#include <boost/program_options.hpp>

#include <optional>
#include <string>
#include <vector>

namespace uavcov::tools {

struct ScenarioOptions {
  std::string file;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> overrides;
};

void add_scenario_options(boost::program_options::options_description& options,
                          ScenarioOptions& target);

// Loads the scenario (the embedded default mission when no file is given) with --seed and --set
// applied (both validated like the file).
// @throws ScenarioError
Scenario load_with_options(const ScenarioOptions& options);

// Parses args against the options with one positional scenario argument. Prints the error and
// returns false on bad usage; `help` is set when --help was given.
bool parse_command_line(const std::vector<std::string>& args,
                        const boost::program_options::options_description& options,
                        const char* positional_name, bool* help);

}  // namespace uavcov::tools
