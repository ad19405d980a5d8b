#include "version.hpp"

#include "uavcov_version.hpp"

#include <fastrtps/config.h>

namespace uavcov::shell {

std::string version_text(std::string_view program) {
  std::string text = std::string(program) + " " + kVersion;
  if (*kGitDescribe != '\0') text += std::string(" (git ") + kGitDescribe + ")";
  return text + ", Fast DDS " + FASTRTPS_VERSION_STR;
}

}  // namespace uavcov::shell
