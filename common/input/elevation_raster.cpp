#include "elevation_raster.hpp"

#include "input_file.hpp"
#include "limits.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace uavcov {

namespace {

[[noreturn]] void fail_at(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The whole token must be a number; from_chars is locale-independent (a French locale must not
// turn "1.5" into an error).
std::optional<double> parse_number(const std::string& token) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || first == last) return std::nullopt;
  return value;
}

bool looks_numeric(const std::string& token) {
  const unsigned char c = static_cast<unsigned char>(token.empty() ? ' ' : token[0]);
  return std::isdigit(c) || c == '-' || c == '+' || c == '.';
}

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  return buffer;
}

}  // namespace

ElevationRaster read_esri_ascii_grid(const std::string& path) {
  std::istringstream in;
  try {
    in.str(read_input_file(path, limits::kMaxElevationBytes));
  } catch (const std::runtime_error& e) {
    std::string why = e.what();
    if (why.rfind("cannot open it: ", 0) == 0) why.erase(0, 16);
    throw std::runtime_error(path + ": cannot open the elevation grid: " + why);
  }
  ElevationRaster r;
  r.source = path;

  // Header: "key value" lines until the first line that starts with a number.
  std::map<std::string, std::pair<double, int>> header;  // key -> (value, line)
  std::string text;
  int line_no = 0;
  std::string first_data_line;
  int first_data_line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    std::istringstream words(text);
    std::string key, value, extra;
    if (!(words >> key)) continue;  // blank line
    if (looks_numeric(key)) {
      first_data_line = text;
      first_data_line_no = line_no;
      break;
    }
    const std::string k = lower(key);
    static const char* const kKeys[] = {"ncols",     "nrows",     "xllcorner", "xllcenter",
                                        "yllcorner", "yllcenter", "cellsize",  "nodata_value"};
    if (std::find(std::begin(kKeys), std::end(kKeys), k) == std::end(kKeys)) {
      fail_at(path, line_no,
              "unknown header key '" + key +
                  "' (expected ncols, nrows, xllcorner or xllcenter, yllcorner or yllcenter, "
                  "cellsize, NODATA_value; non-square dx/dy cells are not supported)");
    }
    if (!(words >> value)) fail_at(path, line_no, "header key '" + key + "' has no value");
    if (words >> extra) fail_at(path, line_no, "header key '" + key + "' has more than one value");
    const auto number = parse_number(value);
    if (!number || !std::isfinite(*number)) {
      fail_at(path, line_no, "header key '" + key + "' needs a number, got '" + value + "'");
    }
    if (!header.emplace(k, std::make_pair(*number, line_no)).second) {
      fail_at(path, line_no, "header key '" + key + "' given twice");
    }
  }
  const auto need = [&](const char* key) -> std::pair<double, int> {
    const auto it = header.find(key);
    if (it == header.end()) throw std::runtime_error(path + ": the header has no " + key);
    return it->second;
  };
  const auto count = [&](const char* key) {
    const auto [v, at] = need(key);
    if (!(v >= 2.0 && v <= 1e6 && v == std::floor(v))) {
      fail_at(path, at, std::string(key) + " must be an integer from 2 to 1000000, got " + fmt(v));
    }
    return static_cast<int>(v);
  };
  r.columns = count("ncols");
  r.rows = count("nrows");
  const auto [cell, cell_line] = need("cellsize");
  if (!(cell > 0.0)) fail_at(path, cell_line, "cellsize must be positive, got " + fmt(cell));
  r.cell = cell;
  const auto corner = [&](const char* corner_key, const char* centre_key) {
    const bool has_corner = header.count(corner_key) != 0;
    const bool has_centre = header.count(centre_key) != 0;
    if (has_corner && has_centre) {
      fail_at(path, header.at(centre_key).second,
              std::string("give ") + corner_key + " or " + centre_key + ", not both");
    }
    if (!has_corner && !has_centre) {
      throw std::runtime_error(path + ": the header has no " + corner_key + " (or " + centre_key +
                               ")");
    }
    return has_corner ? header.at(corner_key).first : header.at(centre_key).first - cell / 2.0;
  };
  r.west = corner("xllcorner", "xllcenter");
  r.south = corner("yllcorner", "yllcenter");
  if (header.count("nodata_value")) r.nodata = header.at("nodata_value").first;

  const auto total = static_cast<std::size_t>(r.columns) * static_cast<std::size_t>(r.rows);
  constexpr std::size_t kMaxCells = 16u << 20;  // 16 Mi cells, 128 MB of doubles
  if (total > kMaxCells) {
    fail_at(path, need("ncols").second,
            "a grid of " + std::to_string(r.columns) + " x " + std::to_string(r.rows) +
                " cells is larger than the 16777216 uavcov reads; crop it to the region first");
  }
  // Heights, in the file's order (north row first), any number per line.
  std::vector<double> file_order;
  file_order.reserve(total);
  const auto take_line = [&](const std::string& data, int at) {
    std::istringstream words(data);
    std::string token;
    while (words >> token) {
      const auto v = parse_number(token);
      if (!v) fail_at(path, at, "expected a height (a number), got '" + token + "'");
      if (file_order.size() == total) {
        fail_at(path, at,
                "more heights than ncols x nrows = " + std::to_string(r.columns) + " x " +
                    std::to_string(r.rows) + " = " + std::to_string(total));
      }
      file_order.push_back(*v);
    }
  };
  if (first_data_line_no > 0) take_line(first_data_line, first_data_line_no);
  while (std::getline(in, text)) take_line(text, ++line_no);
  if (file_order.size() < total) {
    throw std::runtime_error(path + ": expected ncols x nrows = " + std::to_string(r.columns) +
                             " x " + std::to_string(r.rows) + " = " + std::to_string(total) +
                             " heights, found " + std::to_string(file_order.size()) +
                             " before the end of the file (line " + std::to_string(line_no) + ")");
  }
  r.values.resize(total);
  const auto cols = static_cast<std::size_t>(r.columns);
  for (int file_row = 0; file_row < r.rows; ++file_row) {
    const auto j = static_cast<std::size_t>(r.rows - 1 - file_row);
    std::copy_n(file_order.begin() + static_cast<std::ptrdiff_t>(file_row * cols), cols,
                r.values.begin() + static_cast<std::ptrdiff_t>(j * cols));
  }
  return r;
}

ElevationRaster read_elevation_file(const std::string& path) {
  // GDAL opens GeoTIFF files itself: the same checks before it does.
  if (const auto problem = input_file_problem(path, limits::kMaxElevationBytes)) {
    throw std::runtime_error(path + ": cannot read the elevation file: " + *problem);
  }
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : lower(path.substr(dot));
  if (ext == ".asc") return read_esri_ascii_grid(path);
  return read_geotiff(path);
}

GridTerrain grid_for_region(const ElevationRaster& r, const RegionSpec& region,
                            double height_scale, double height_offset) {
  const double east = r.west + r.columns * r.cell;
  const double north = r.south + r.rows * r.cell;
  // A rounding allowance, so a 100 m grid of 0.1 m cells written with %g still covers 100 m.
  const double slack = 1e-6 * r.cell;
  if (r.west > slack || r.south > slack || east < region.width - slack ||
      north < region.height - slack) {
    throw std::runtime_error(
        r.source + ": the grid covers x " + fmt(r.west) + " to " + fmt(east) + " m, y " +
        fmt(r.south) + " to " + fmt(north) + " m, but the scenario's region is x 0 to " +
        fmt(region.width) + " m, y 0 to " + fmt(region.height) +
        " m; the grid must cover the whole region (same coordinates: origin at the region's "
        "lower-left corner)");
  }
  // Node (cell centre) index range whose rectangle holds the region; clamped to the file, where
  // the last half cell is covered by the edge extension.
  const auto range = [&](double lo_edge, double extent, int n) {
    int lo = static_cast<int>(std::floor((0.0 - lo_edge) / r.cell - 0.5));
    int hi = static_cast<int>(std::ceil((extent - lo_edge) / r.cell - 0.5));
    lo = std::clamp(lo, 0, n - 1);
    hi = std::clamp(hi, 0, n - 1);
    if (hi == lo) {  // a bilinear cell needs two nodes each way
      if (hi + 1 < n) {
        ++hi;
      } else {
        --lo;
      }
    }
    return std::make_pair(lo, hi);
  };
  const auto [i0, i1] = range(r.west, region.width, r.columns);
  const auto [j0, j1] = range(r.south, region.height, r.rows);
  const int columns = i1 - i0 + 1;
  const int rows = j1 - j0 + 1;
  if (static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows) > kMaxGridNodes) {
    throw std::runtime_error(r.source + ": the part of the grid over the region is " +
                             std::to_string(columns) + " x " + std::to_string(rows) +
                             " nodes, more than the " + std::to_string(kMaxGridNodes) +
                             " the terrain topic carries; resample it coarser");
  }
  std::vector<float> heights;
  heights.reserve(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double v = r.values[static_cast<std::size_t>(j) * static_cast<std::size_t>(r.columns) +
                                static_cast<std::size_t>(i)];
      const double x = r.west + (i + 0.5) * r.cell;
      const double y = r.south + (j + 0.5) * r.cell;
      const std::string where = "column " + std::to_string(i) + ", row " +
                                std::to_string(r.rows - 1 - j) + " from the top (x " + fmt(x) +
                                " m, y " + fmt(y) + " m)";
      if ((r.nodata && v == *r.nodata) || !std::isfinite(v)) {
        throw std::runtime_error(r.source + ": no data at " + where +
                                 ", inside the region; every cell over the region needs a height");
      }
      const auto h = static_cast<float>(height_scale * v + height_offset);
      if (!std::isfinite(h)) {
        throw std::runtime_error(r.source + ": the height at " + where +
                                 " is not finite after height_scale and height_offset");
      }
      heights.push_back(h);
    }
  }
  const Vec2 origin(r.west + (i0 + 0.5) * r.cell, r.south + (j0 + 0.5) * r.cell);
  return GridTerrain(columns, rows, origin, r.cell, std::move(heights));
}

}  // namespace uavcov
