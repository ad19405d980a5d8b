#include "resources.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#ifndef UAVCOV_DATA_FROM_BIN
#error "UAVCOV_DATA_FROM_BIN (the path from bin/ to share/uavcov/) is set by tools/resources/CMakeLists.txt"
#endif

namespace uavcov::tools {

namespace fs = std::filesystem;

fs::path executable_folder() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : self.parent_path();
}

fs::path data_folder(const fs::path& bin_folder) {
  return (bin_folder / UAVCOV_DATA_FROM_BIN).lexically_normal();
}

fs::path shipped_path(std::string_view relative, const char* override_variable,
                      const fs::path& bin_folder) {
  if (const char* p = std::getenv(override_variable); p != nullptr && *p != '\0') {
    if (!fs::exists(p)) {
      throw ResourceError(std::string(override_variable) + "=" + p + ": no such file or folder");
    }
    return p;
  }
  const fs::path path = data_folder(bin_folder) / relative;
  if (!fs::exists(path)) {
    throw ResourceError(path.string() + " not found (uavcov's shipped files go to share/uavcov/ "
                        "beside its bin/ folder: build or install it; or set " +
                        override_variable + ")");
  }
  return path;
}

}  // namespace uavcov::tools
