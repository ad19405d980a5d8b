// The one place uavcov calls GDAL: GeoTIFF (and any raster GDAL reads) to and from an
// ElevationRaster.
#include "elevation_raster.hpp"

#include <cpl_error.h>
#include <gdal_priv.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace uavcov {

namespace {

// GDAL prints its errors on stderr by default; uavcov reports one error of its own instead.
struct QuietGdal {
  QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

std::string gdal_reason() {
  const char* msg = CPLGetLastErrorMsg();
  return msg != nullptr && *msg != '\0' ? std::string(": ") + msg : std::string();
}

void register_drivers() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
}

}  // namespace

ElevationRaster read_geotiff(const std::string& path) {
  register_drivers();
  const QuietGdal quiet;
  CPLErrorReset();
  GDALDatasetUniquePtr ds(
      GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) throw std::runtime_error(path + ": cannot read the elevation raster" + gdal_reason());
  if (ds->GetRasterCount() < 1) throw std::runtime_error(path + ": the raster has no band");
  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None) {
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
  r.columns = ds->GetRasterXSize();
  r.rows = ds->GetRasterYSize();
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
  GDALRasterBand* band = ds->GetRasterBand(1);
  std::vector<double> file_order(total);
  if (band->RasterIO(GF_Read, 0, 0, r.columns, r.rows, file_order.data(), r.columns, r.rows,
                     GDT_Float64, 0, 0) != CE_None) {
    throw std::runtime_error(path + ": cannot read band 1" + gdal_reason());
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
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
  register_drivers();
  const QuietGdal quiet;
  CPLErrorReset();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (driver == nullptr) throw std::runtime_error(path + ": GDAL has no GTiff driver");
  GDALDatasetUniquePtr ds(
      driver->Create(path.c_str(), r.columns, r.rows, 1, GDT_Float64, nullptr));
  if (!ds) throw std::runtime_error(path + ": cannot create the GeoTIFF" + gdal_reason());
  double gt[6] = {r.west, r.cell, 0.0, r.south + r.rows * r.cell, 0.0, -r.cell};
  ds->SetGeoTransform(gt);
  const auto cols = static_cast<std::size_t>(r.columns);
  std::vector<double> file_order(r.values.size());
  for (int file_row = 0; file_row < r.rows; ++file_row) {
    const auto j = static_cast<std::size_t>(r.rows - 1 - file_row);
    for (std::size_t i = 0; i < cols; ++i) {
      file_order[static_cast<std::size_t>(file_row) * cols + i] = r.values[j * cols + i];
    }
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (r.nodata) band->SetNoDataValue(*r.nodata);
  if (band->RasterIO(GF_Write, 0, 0, r.columns, r.rows, file_order.data(), r.columns, r.rows,
                     GDT_Float64, 0, 0) != CE_None) {
    throw std::runtime_error(path + ": cannot write the GeoTIFF" + gdal_reason());
  }
  ds.reset();  // closing flushes the file
}

}  // namespace uavcov
