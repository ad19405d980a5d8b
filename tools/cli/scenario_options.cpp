#include "scenario_options.hpp"

#include "checked_options.hpp"
#include "default_mission.hpp"
#include "scenario_loader.hpp"

#include <iostream>

namespace po = boost::program_options;

namespace uavcov::tools {

void add_scenario_options(po::options_description& options, ScenarioOptions& target) {
  options.add_options()
      ("scenario", po::value(&target.file),
       "scenario YAML file (docs/scenario.md); without one, the embedded default mission "
       "(figure 9's)")
      ("seed",
       po::value<options::Unsigned>()->notifier(
           [&target](const options::Unsigned& s) { target.seed = s.value; }),
       "seed of the measurement errors and speed fluctuations (overrides the file's)")
      ("set", po::value(&target.overrides)->composing(),
       "override a scenario key, e.g. --set uav.vmax=0.5 (repeatable)");
}

Scenario load_with_options(const ScenarioOptions& options) {
  std::vector<std::string> overrides = options.overrides;
  if (options.seed) overrides.push_back("seed=" + std::to_string(*options.seed));
  if (options.file.empty()) return load_scenario_text(default_mission_yaml(), kDefaultMissionName, overrides);
  return load_scenario_file(options.file, overrides);
}

bool parse_command_line(const std::vector<std::string>& args,
                        const po::options_description& options, const char* positional_name,
                        bool* help) {
  po::positional_options_description positional;
  if (positional_name != nullptr) positional.add(positional_name, 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    *help = vm.count("help") > 0;
    if (*help) return true;
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "uavcov: " << e.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace uavcov::tools
