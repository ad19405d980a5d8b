#pragma once
// Elevation files (digital elevation models) as read from disk, and the height grid over a
// scenario's region cut from them. ESRI ASCII grids are parsed here; GeoTIFF goes through GDAL,
// used in geotiff_io.cpp only.
#include "grid_terrain.hpp"
#include "scenario.hpp"

#include <optional>
#include <string>
#include <vector>

namespace uavcov {

// One value per cell, at the cell's centre, in the file's own units and coordinates.
struct ElevationRaster {
  std::string source;          // the file, for messages
  int columns = 0;             // along x (east)
  int rows = 0;                // along y (north)
  double west = 0.0;           // x of the grid's lower-left corner, m
  double south = 0.0;          // y of the grid's lower-left corner, m
  double cell = 0.0;           // square cell size, m
  std::vector<double> values;  // row-major, row 0 the southernmost (files store north first)
  std::optional<double> nodata;
};

// ESRI ASCII grid (.asc): header keys ncols, nrows, xllcorner or xllcenter, yllcorner or
// yllcenter, cellsize, optional NODATA_value (case-insensitive), then nrows rows of ncols heights,
// the northernmost first.
// @throws std::runtime_error "file:line: what was expected, what was found", or "file: ..." for
//         a missing file or a header key that never came.
ElevationRaster read_esri_ascii_grid(const std::string& path);

// GeoTIFF (or any single-band raster GDAL reads) with a north-up or south-up geotransform and
// square cells; band 1 is the height.
// @throws std::runtime_error naming the file and what is wrong.
ElevationRaster read_geotiff(const std::string& path);

// Writes a north-up single-band Float64 GeoTIFF holding the raster (no CRS: uavcov works in the
// region's own metres). For tests and for converting generated grids.
// @throws std::runtime_error naming the file when GDAL cannot write it.
void write_geotiff(const std::string& path, const ElevationRaster& raster);

// .asc by its extension, everything else through GDAL.
ElevationRaster read_elevation_file(const std::string& path);

// The nodes (cell centres) that cover the region, as heights scale * value + offset. The file's
// cells must cover the whole region; between the outer cell centres and the file's edge the
// edge heights extend (GridTerrain's clamping), so a grid whose edge is the region's edge works.
// @throws std::runtime_error naming the file when the grid does not cover the region, holds
//         NODATA (or a non-finite value) among the nodes over the region, or is too large.
GridTerrain grid_for_region(const ElevationRaster& raster, const RegionSpec& region,
                            double height_scale = 1.0, double height_offset = 0.0);

}  // namespace uavcov
