// The one place uavcov calls GDAL: GeoTIFF (and any raster GDAL reads) to and from an
// ElevationRaster. GDAL and the hundred libraries it needs are loaded when a raster is first
// read or written, not linked: relocating them took a third of a short `uavcov sim`'s
// instructions (docs/benchmarks.md), for the missions that read no GeoTIFF.
#include "elevation_raster.hpp"

#include <cpl_error.h>
#include <gdal.h>
#include <dlfcn.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace uavcov {

namespace {

// GDAL's C API, as far as uavcov uses it, looked up in the library loaded at run time.
struct Gdal {
  decltype(&::GDALAllRegister) all_register = nullptr;
  decltype(&::CPLPushErrorHandler) push_error_handler = nullptr;
  decltype(&::CPLPopErrorHandler) pop_error_handler = nullptr;
  decltype(&::CPLQuietErrorHandler) quiet_error_handler = nullptr;
  decltype(&::CPLErrorReset) error_reset = nullptr;
  decltype(&::CPLGetLastErrorMsg) last_error_message = nullptr;
  decltype(&::GDALOpenEx) open = nullptr;
  decltype(&::GDALClose) close = nullptr;
  decltype(&::GDALGetRasterCount) raster_count = nullptr;
  decltype(&::GDALGetGeoTransform) get_geo_transform = nullptr;
  decltype(&::GDALSetGeoTransform) set_geo_transform = nullptr;
  decltype(&::GDALGetRasterXSize) columns = nullptr;
  decltype(&::GDALGetRasterYSize) rows = nullptr;
  decltype(&::GDALGetRasterBand) band = nullptr;
  decltype(&::GDALRasterIO) raster_io = nullptr;
  decltype(&::GDALGetRasterNoDataValue) get_nodata = nullptr;
  decltype(&::GDALSetRasterNoDataValue) set_nodata = nullptr;
  decltype(&::GDALGetDriverByName) driver_by_name = nullptr;
  decltype(&::GDALCreate) create = nullptr;
  std::string failure;  // why GDAL could not be loaded; empty once it is
};

template <typename Function>
void bind(void* library, const char* name, Function& f, std::string& failure) {
  f = reinterpret_cast<Function>(dlsym(library, name));
  if (f == nullptr && failure.empty()) failure = std::string("it has no ") + name;
}

// Loaded once per process and never unloaded (GDAL's drivers stay registered).
const Gdal& gdal() {
  static const Gdal loaded = [] {
    Gdal g;
    void* library = dlopen(UAVCOV_GDAL_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* why = dlerror();
      g.failure = std::string("cannot load GDAL (") + UAVCOV_GDAL_LIBRARY +
                  "): " + (why != nullptr ? why : "unknown error");
      return g;
    }
    bind(library, "GDALAllRegister", g.all_register, g.failure);
    bind(library, "CPLPushErrorHandler", g.push_error_handler, g.failure);
    bind(library, "CPLPopErrorHandler", g.pop_error_handler, g.failure);
    bind(library, "CPLQuietErrorHandler", g.quiet_error_handler, g.failure);
    bind(library, "CPLErrorReset", g.error_reset, g.failure);
    bind(library, "CPLGetLastErrorMsg", g.last_error_message, g.failure);
    bind(library, "GDALOpenEx", g.open, g.failure);
    bind(library, "GDALClose", g.close, g.failure);
    bind(library, "GDALGetRasterCount", g.raster_count, g.failure);
    bind(library, "GDALGetGeoTransform", g.get_geo_transform, g.failure);
    bind(library, "GDALSetGeoTransform", g.set_geo_transform, g.failure);
    bind(library, "GDALGetRasterXSize", g.columns, g.failure);
    bind(library, "GDALGetRasterYSize", g.rows, g.failure);
    bind(library, "GDALGetRasterBand", g.band, g.failure);
    bind(library, "GDALRasterIO", g.raster_io, g.failure);
    bind(library, "GDALGetRasterNoDataValue", g.get_nodata, g.failure);
    bind(library, "GDALSetRasterNoDataValue", g.set_nodata, g.failure);
    bind(library, "GDALGetDriverByName", g.driver_by_name, g.failure);
    bind(library, "GDALCreate", g.create, g.failure);
    if (!g.failure.empty()) {
      g.failure = std::string("cannot use GDAL (") + UAVCOV_GDAL_LIBRARY + "): " + g.failure;
      return g;
    }
    g.all_register();
    return g;
  }();
  return loaded;
}

// GDAL, loaded, or one error naming the file and why GDAL is missing.
const Gdal& gdal_for(const std::string& path) {
  const Gdal& g = gdal();
  if (!g.failure.empty()) throw std::runtime_error(path + ": " + g.failure);
  return g;
}

// GDAL prints its errors on stderr by default; uavcov reports one error of its own instead.
struct QuietGdal {
  explicit QuietGdal(const Gdal& g) : g_(g) {
    g_.push_error_handler(g_.quiet_error_handler);
    g_.error_reset();
  }
  ~QuietGdal() { g_.pop_error_handler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;

  std::string reason() const {
    const char* msg = g_.last_error_message();
    return msg != nullptr && *msg != '\0' ? std::string(": ") + msg : std::string();
  }

 private:
  const Gdal& g_;
};

// Closes the dataset (which flushes a written file) when it goes out of scope.
class Dataset {
 public:
  Dataset(const Gdal& g, GDALDatasetH handle) : g_(g), handle_(handle) {}
  ~Dataset() { close(); }
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;
  GDALDatasetH get() const { return handle_; }
  void close() {
    if (handle_ != nullptr) g_.close(std::exchange(handle_, nullptr));
  }

 private:
  const Gdal& g_;
  GDALDatasetH handle_;
};

}  // namespace

ElevationRaster read_geotiff(const std::string& path) {
  const Gdal& g = gdal_for(path);
  const QuietGdal quiet(g);
  const Dataset ds(g, g.open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr,
                             nullptr));
  if (ds.get() == nullptr) {
    throw std::runtime_error(path + ": cannot read the elevation raster" + quiet.reason());
  }
  if (g.raster_count(ds.get()) < 1) throw std::runtime_error(path + ": the raster has no band");
  double gt[6];
  if (g.get_geo_transform(ds.get(), gt) != CE_None) {
    throw std::runtime_error(path + ": the raster has no geotransform; uavcov needs its corner "
                                    "position and cell size");
  }
  if (gt[2] != 0.0 || gt[4] != 0.0) {
    throw std::runtime_error(path + ": the raster is rotated (geotransform terms 2 and 4 are not "
                                    "0); resample it north-up first");
  }
  const double cell = gt[1];
  if (!(cell > 0.0) || !(std::abs(std::abs(gt[5]) - cell) <= 1e-9 * cell)) {
    throw std::runtime_error(path + ": cells must be square with a positive size (pixel width " +
                             std::to_string(gt[1]) + ", height " + std::to_string(gt[5]) + ")");
  }
  ElevationRaster r;
  r.source = path;
  r.columns = g.columns(ds.get());
  r.rows = g.rows(ds.get());
  r.cell = cell;
  if (r.columns < 2 || r.rows < 2) {
    throw std::runtime_error(path + ": the raster needs at least 2 x 2 cells");
  }
  const auto total = static_cast<std::size_t>(r.columns) * static_cast<std::size_t>(r.rows);
  if (total > (16u << 20)) {
    throw std::runtime_error(path + ": a raster of " + std::to_string(r.columns) + " x " +
                             std::to_string(r.rows) +
                             " cells is larger than the 16777216 uavcov reads; crop it first");
  }
  r.west = gt[0];
  const bool north_up = gt[5] < 0.0;
  r.south = north_up ? gt[3] + r.rows * gt[5] : gt[3];
  GDALRasterBandH band = g.band(ds.get(), 1);
  std::vector<double> file_order(total);
  if (g.raster_io(band, GF_Read, 0, 0, r.columns, r.rows, file_order.data(), r.columns, r.rows,
                  GDT_Float64, 0, 0) != CE_None) {
    throw std::runtime_error(path + ": cannot read band 1" + quiet.reason());
  }
  int has_nodata = 0;
  const double nodata = g.get_nodata(band, &has_nodata);
  if (has_nodata) r.nodata = nodata;
  // GDAL row 0 is the first row stored: the north one for a north-up raster.
  r.values.resize(total);
  const auto cols = static_cast<std::size_t>(r.columns);
  for (int file_row = 0; file_row < r.rows; ++file_row) {
    const auto j = static_cast<std::size_t>(north_up ? r.rows - 1 - file_row : file_row);
    for (std::size_t i = 0; i < cols; ++i) {
      r.values[j * cols + i] = file_order[static_cast<std::size_t>(file_row) * cols + i];
    }
  }
  return r;
}

void write_geotiff(const std::string& path, const ElevationRaster& r) {
  const Gdal& g = gdal_for(path);
  const QuietGdal quiet(g);
  GDALDriverH driver = g.driver_by_name("GTiff");
  if (driver == nullptr) throw std::runtime_error(path + ": GDAL has no GTiff driver");
  Dataset ds(g, g.create(driver, path.c_str(), r.columns, r.rows, 1, GDT_Float64, nullptr));
  if (ds.get() == nullptr) {
    throw std::runtime_error(path + ": cannot create the GeoTIFF" + quiet.reason());
  }
  double gt[6] = {r.west, r.cell, 0.0, r.south + r.rows * r.cell, 0.0, -r.cell};
  g.set_geo_transform(ds.get(), gt);
  const auto cols = static_cast<std::size_t>(r.columns);
  std::vector<double> file_order(r.values.size());
  for (int file_row = 0; file_row < r.rows; ++file_row) {
    const auto j = static_cast<std::size_t>(r.rows - 1 - file_row);
    for (std::size_t i = 0; i < cols; ++i) {
      file_order[static_cast<std::size_t>(file_row) * cols + i] = r.values[j * cols + i];
    }
  }
  GDALRasterBandH band = g.band(ds.get(), 1);
  if (r.nodata) g.set_nodata(band, *r.nodata);
  if (g.raster_io(band, GF_Write, 0, 0, r.columns, r.rows, file_order.data(), r.columns, r.rows,
                  GDT_Float64, 0, 0) != CE_None) {
    throw std::runtime_error(path + ": cannot write the GeoTIFF" + quiet.reason());
  }
  ds.close();  // closing flushes the file
}

}  // namespace uavcov
