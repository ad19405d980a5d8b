#pragma once
// What uavcov ships beside its executables (the scenarios, the plotting script), found from
// where the running executable is. The build tree and an installed prefix have the same layout,
//   <prefix>/bin/uavcov ...
//   <prefix>/share/uavcov/scenarios/, plot/uavcov_plot.py, idl/uavcov.idl
// (the build tree's share/uavcov/ links back to the source files), so the one rule below serves
// both; the bin-to-share path comes from GNUInstallDirs when CMake configures.
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace uavcov::tools {

class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folder of the running executable (from /proc/self/exe), "." if that cannot be read.
std::filesystem::path executable_folder();

// <prefix>/share/uavcov for an executable in `bin_folder` (<prefix>/bin).
std::filesystem::path data_folder(const std::filesystem::path& bin_folder = executable_folder());

// The shipped file or folder `relative` (e.g. "scenarios") under data_folder(bin_folder), or
// what the environment variable `override_variable` names when it is set and not empty.
// @throws ResourceError naming the path looked at and the variable when it does not exist.
std::filesystem::path shipped_path(std::string_view relative, const char* override_variable,
                                   const std::filesystem::path& bin_folder = executable_folder());

}  // namespace uavcov::tools
