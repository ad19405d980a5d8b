#pragma once
// The subcommands of the `uavcov` front door. Each returns the process exit code:
// 0 success, 1 the run failed, 2 bad usage or bad input.
#include "exit_status.hpp"

#include <string>
#include <vector>

namespace uavcov::tools {

int sim_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int run_command(const std::vector<std::string>& args);
int figure_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
int report_command(const std::vector<std::string>& args);
int paper_command(const std::vector<std::string>& args);
int certs_command(const std::vector<std::string>& args);
int replay_command(const std::vector<std::string>& args);
int compose_command(const std::vector<std::string>& args);

}  // namespace uavcov::tools
