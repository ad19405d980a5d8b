// uavcov: the front door. Dispatches to a subcommand; each parses its own options.
#include "commands.hpp"
#include "version.hpp"

#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

struct Command {
  std::function<int(const std::vector<std::string>&)> run;
  const char* summary;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"sim", {uavcov::tools::sim_command, "run a scenario in one process and write its report"}},
      {"check", {uavcov::tools::check_command,
                 "validate a scenario and print the paper's conditions and bounds for it"}},
      {"run", {uavcov::tools::run_command,
               "fly a scenario with world, UAVs and monitor as processes over DDS"}},
      {"figure", {uavcov::tools::figure_command, "regenerate figure 6-12 of the paper (plots and page)"}},
      {"paper", {uavcov::tools::paper_command,
                 "regenerate every table of docs/results.md (and the figures) from the scenarios"}},
      {"sweep", {uavcov::tools::sweep_command, "tau over ranges of scenario keys and seeds, in process"}},
      {"replay", {uavcov::tools::replay_command,
                  "run the monitor again on a recording (--record) and write its report"}},
      {"report", {uavcov::tools::report_command, "(re)draw the plots and report.html of a report folder"}},
      {"certs", {uavcov::tools::certs_command,
                 "make the certificates and permissions of a secured team (DDS Security)"}},
      {"compose", {uavcov::tools::compose_command,
                   "write the compose file of a scenario's swarm, one container per process"}},
  };
  return table;
}

void usage(std::ostream& out) {
  out << "usage: uavcov COMMAND [options]   (uavcov COMMAND --help for its options)\n"
         "       uavcov --version\n\ncommands:\n";
  for (const auto& [name, c] : commands()) out << "  " << name << std::string(10 - name.size(), ' ') << c.summary << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? uavcov::kExitUsage : uavcov::kExitOk;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::cout << uavcov::shell::version_text("uavcov") << '\n';
    return uavcov::kExitOk;
  }
  const auto it = commands().find(argv[1]);
  if (it == commands().end()) {
    std::cerr << "uavcov: unknown command '" << argv[1] << "'\n";
    usage(std::cerr);
    return uavcov::kExitUsage;
  }
  return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
}
