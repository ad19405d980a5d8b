// Elevation files: ESRI ASCII grids and GeoTIFF (written here through GDAL at run time), cut to
// the region, and every error a bad file or a bad fit to the region gives.
#include "elevation_raster.hpp"
#include "terrain_factory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace uavcov {
namespace {

namespace fs = std::filesystem;

class ElevationFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("uavcov-dem-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = folder_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // The message of the runtime_error `f` throws (empty when it throws none).
  template <typename F>
  static std::string error_of(F&& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path folder_;
};

// A 4 x 3 grid of 10 m cells covering x 0-40, y 0-30, heights = 10 * file row + column:
// the north row (file row 0) is 0 1 2 3.
const char* const kSmallGrid =
    "ncols 4\n"
    "nrows 3\n"
    "xllcorner 0\n"
    "yllcorner 0\n"
    "cellsize 10\n"
    "NODATA_value -9999\n"
    "0 1 2 3\n"
    "10 11 12 13\n"
    "20 21 22 23\n";

TEST_F(ElevationFiles, ReadsAnAsciiGridNorthRowFirst) {
  const std::string path = write("small.asc", kSmallGrid);
  const ElevationRaster r = read_esri_ascii_grid(path);
  EXPECT_EQ(r.columns, 4);
  EXPECT_EQ(r.rows, 3);
  EXPECT_EQ(r.cell, 10.0);
  ASSERT_EQ(r.values.size(), 12u);
  EXPECT_EQ(r.values[0], 20.0);   // south-west cell: the file's last row
  EXPECT_EQ(r.values[11], 3.0);   // north-east cell: the file's first row
  ASSERT_TRUE(r.nodata);
  // Cut to a 40 x 30 region: nodes are the cell centres (5, 5) ... (35, 25).
  const GridTerrain g = grid_for_region(r, RegionSpec{40.0, 30.0});
  EXPECT_EQ(g.columns(), 4);
  EXPECT_EQ(g.rows(), 3);
  EXPECT_EQ(g.origin(), Vec2(5.0, 5.0));
  EXPECT_DOUBLE_EQ(g.height(Vec2(5.0, 25.0)), 0.0);
  EXPECT_DOUBLE_EQ(g.height(Vec2(10.0, 5.0)), 20.5);
  EXPECT_DOUBLE_EQ(g.height(Vec2(0.0, 0.0)), 20.0);  // the half cell at the edge extends
  EXPECT_DOUBLE_EQ(g.max_height(), 23.0);
}

TEST_F(ElevationFiles, CentreCornersScaleOffsetAndCropping) {
  // xllcenter/yllcenter give the centre of the south-west cell; the region is a part of the grid.
  const std::string path = write("centre.asc",
                                 "NCOLS 5\nNROWS 5\nXLLCENTER -5\nYLLCENTER -5\nCELLSIZE 5\n"
                                 "-9999 -9999 -9999 -9999 -9999\n"
                                 "1 1 1 1 -9999\n"
                                 "1 2 2 1 -9999\n"
                                 "1 2 3 1 -9999\n"
                                 "1 1 1 1 -9999\n");
  const ElevationRaster r = read_esri_ascii_grid(path);
  EXPECT_EQ(r.west, -7.5);
  EXPECT_EQ(r.south, -7.5);
  EXPECT_FALSE(r.nodata);  // no NODATA_value key: -9999 is a height, and lies outside the region
  const GridTerrain g = grid_for_region(r, RegionSpec{10.0, 10.0}, 2.0, 1.0);
  EXPECT_EQ(g.columns(), 3);  // of the centres -5 ... 15, the region needs 0, 5 and 10
  EXPECT_EQ(g.rows(), 3);
  EXPECT_EQ(g.origin(), Vec2(0.0, 0.0));
  EXPECT_DOUBLE_EQ(g.height(Vec2(5.0, 0.0)), 2.0 * 3.0 + 1.0);
  EXPECT_DOUBLE_EQ(g.max_height(), 7.0);
}

TEST_F(ElevationFiles, EveryAsciiGridErrorNamesTheFileAndLine) {
  struct Case {
    const char* name;
    std::string text;
    std::string expected;  // part of the message after the file name
  };
  const std::string body = "0 1 2 3\n10 11 12 13\n20 21 22 23\n";
  const std::string head = "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n";
  const std::vector<Case> cases = {
      {"unknown_key", "ncols 4\nnrows 3\ndx 10\n" + body, ":3: unknown header key 'dx'"},
      {"bad_value", "ncols four\n" + body, ":1: header key 'ncols' needs a number, got 'four'"},
      {"no_value", "ncols\n" + body, ":1: header key 'ncols' has no value"},
      {"two_values", "ncols 4 5\n" + body, ":1: header key 'ncols' has more than one value"},
      {"twice", "ncols 4\nncols 4\n" + body, ":2: header key 'ncols' given twice"},
      {"fractional", "ncols 4.5\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n" + body,
       ":1: ncols must be an integer from 2 to 1000000, got 4.500"},
      {"no_nrows", "ncols 4\nxllcorner 0\nyllcorner 0\ncellsize 10\n" + body,
       ": the header has no nrows"},
      {"no_cellsize", "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\n" + body,
       ": the header has no cellsize"},
      {"no_corner", "ncols 4\nnrows 3\nyllcorner 0\ncellsize 10\n" + body,
       ": the header has no xllcorner (or xllcenter)"},
      {"both_corners", "ncols 4\nnrows 3\nxllcorner 0\nxllcenter 5\nyllcorner 0\ncellsize 10\n" + body,
       ":4: give xllcorner or xllcenter, not both"},
      {"zero_cell", "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 0\n" + body,
       ":5: cellsize must be positive"},
      {"bad_height", head + "0 1 2 3\n10 x 12 13\n20 21 22 23\n",
       ":7: expected a height (a number), got 'x'"},
      {"too_few", head + "0 1 2 3\n10 11 12 13\n",
       ": expected ncols x nrows = 4 x 3 = 12 heights, found 8 before the end of the file"},
      {"too_many", head + body + "30 31\n", ":9: more heights than ncols x nrows = 4 x 3 = 12"},
  };
  for (const Case& c : cases) {
    const std::string path = write(std::string(c.name) + ".asc", c.text);
    const std::string message = error_of([&] { read_esri_ascii_grid(path); });
    EXPECT_EQ(message.rfind(path, 0), 0u) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << c.name << ": got '" << message << "', expected it to contain '" << c.expected << "'";
  }
  const std::string missing = (folder_ / "missing.asc").string();
  EXPECT_NE(error_of([&] { read_esri_ascii_grid(missing); })
                .find(missing + ": cannot open the elevation grid: No such file"),
            std::string::npos);
}

TEST_F(ElevationFiles, GridThatDoesNotCoverTheRegionIsAnError) {
  const std::string path = write("small.asc", kSmallGrid);
  const ElevationRaster r = read_esri_ascii_grid(path);
  const std::string message = error_of([&] { grid_for_region(r, RegionSpec{100.0, 30.0}); });
  EXPECT_NE(message.find(path + ": the grid covers x 0.000 to 40.000 m, y 0.000 to 30.000 m, but "
                                "the scenario's region is x 0 to 100.000 m"),
            std::string::npos)
      << message;
}

TEST_F(ElevationFiles, NodataInsideTheRegionIsAnError) {
  const std::string path =
      write("hole.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\n"
                        "NODATA_value -9999\n1 1 -9999\n1 1 1\n");
  const ElevationRaster r = read_esri_ascii_grid(path);
  const std::string message = error_of([&] { grid_for_region(r, RegionSpec{30.0, 20.0}); });
  EXPECT_NE(message.find(path + ": no data at column 2, row 0 from the top (x 25.000 m, y 15.000 m)"),
            std::string::npos)
      << message;
  // The same hole outside a smaller region (x 0-10 needs the centres at 5 and 15 only) is fine.
  EXPECT_NO_THROW(grid_for_region(r, RegionSpec{10.0, 20.0}));
}

TEST_F(ElevationFiles, ReadsAGeoTiffWrittenThroughGdal) {
  // GIVEN the small grid written as a GeoTIFF at run time (no binary file is committed)
  ElevationRaster source = read_esri_ascii_grid(write("small.asc", kSmallGrid));
  const std::string tif = (folder_ / "small.tif").string();
  write_geotiff(tif, source);
  // THEN reading it back gives the same cells, corner and cell size
  const ElevationRaster r = read_geotiff(tif);
  EXPECT_EQ(r.columns, source.columns);
  EXPECT_EQ(r.rows, source.rows);
  EXPECT_EQ(r.west, source.west);
  EXPECT_EQ(r.south, source.south);
  EXPECT_EQ(r.cell, source.cell);
  EXPECT_EQ(r.values, source.values);
  ASSERT_TRUE(r.nodata);
  EXPECT_EQ(*r.nodata, -9999.0);
  // and through a scenario: kind grid, by the file's extension
  Scenario s;
  s.region = RegionSpec{40.0, 30.0};
  s.terrain.kind = TerrainKind::grid_file;
  s.terrain.file = tif;
  const auto terrain = make_terrain(s);
  EXPECT_DOUBLE_EQ(terrain->height(Vec2(10.0, 5.0)), 20.5);
  EXPECT_DOUBLE_EQ(terrain->max_height(), 23.0);
}

TEST_F(ElevationFiles, UnreadableGeoTiffIsAnError) {
  const std::string path = write("broken.tif", "this is not a GeoTIFF\n");
  const std::string message = error_of([&] { read_geotiff(path); });
  EXPECT_EQ(message.rfind(path + ": cannot read the elevation raster", 0), 0u) << message;
  const std::string missing = (folder_ / "missing.tif").string();
  EXPECT_EQ(error_of([&] { read_geotiff(missing); }).rfind(missing + ": cannot read", 0), 0u);
}

TEST_F(ElevationFiles, ScenarioGridErrorsComeThroughMakeTerrain) {
  Scenario s;
  s.terrain.kind = TerrainKind::grid_file;
  s.terrain.file = write("small.asc", kSmallGrid);  // 40 x 30 m, the default region is 100 x 100
  const std::string message = error_of([&] { make_terrain(s); });
  EXPECT_NE(message.find("the grid must cover the whole region"), std::string::npos) << message;
}

}  // namespace
}  // namespace uavcov
