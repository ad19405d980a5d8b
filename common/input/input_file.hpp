#pragma once
// Reading an input file (a scenario, an elevation grid) safely: only a regular file, and only up
// to a size limit. A device (/dev/zero), a FIFO or a huge file is refused before anything is
// read, so that a wrong path neither hangs nor eats the machine's memory.
#include <cstdint>
#include <optional>
#include <string>

namespace uavcov {

// What is wrong with `path` as an input file of at most `max_bytes`, or nothing when it is a
// regular file within the limit. (For files another library opens, such as GDAL's GeoTIFF.)
std::optional<std::string> input_file_problem(const std::string& path, std::uintmax_t max_bytes);

// The whole content of `path`. Opened without blocking (a FIFO does not wait for a writer) and
// checked on the open file, so what is read is what was checked.
// @throws std::runtime_error whose what() is the problem alone ("a FIFO", "a character device",
// "20000000 bytes, more than the 16777216 allowed", "cannot open it: ..."): callers add the path.
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace uavcov
