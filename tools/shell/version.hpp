#pragma once
// What `--version` prints on every executable: the program, uavcov's version (the CMake project
// version and `git describe` of the tree it was built from, uavcov_version.hpp) and the Fast DDS
// it was built against.
#include <string>
#include <string_view>

namespace uavcov::shell {

// "uavcov-world 0.1.0 (git 44cb08e), Fast DDS 2.9.1"
std::string version_text(std::string_view program);

}  // namespace uavcov::shell
