// Raster sampling (raster_grid.hpp) on GeoTIFF and ESRI ASCII files made here: cell centres,
// bilinear interpolation inside, the half cell at the edges, beyond the edges, no-data cells,
// pixel-is-point files; and each file the reader refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <cpl_conv.h>
#include <gdal_priv.h>

#include "gis_files.hpp"
#include "seiche/gis/gis_error.hpp"
#include "seiche/gis/raster.hpp"

namespace seiche::gis_test {
namespace {

using gis::Raster;
using gis::SampleStatus;

// 4 columns x 3 rows of 10 m cells, north-up: cell (i, j) has its centre at (1005 + 10 i,
// 5025 - 10 j).
constexpr double kX0 = 1000, kY0 = 5030, kCell = 10;
constexpr int kColumns = 4, kRows = 3;

/// A function bilinear in the cell coordinates (u, v), so bilinear interpolation of its cell
/// values reproduces it exactly everywhere between the centres.
double bilinear_field(double u, double v) { return 2 + 0.5 * u - 0.25 * v + 0.1 * u * v; }
double u_of(double x) { return (x - (kX0 + kCell / 2)) / kCell; }
double v_of(double y) { return ((kY0 - kCell / 2) - y) / kCell; }

RasterSpec grid_spec(const std::vector<double>& values) {
  RasterSpec spec;
  spec.columns = kColumns, spec.rows = kRows;
  spec.geotransform = {kX0, kCell, 0, kY0, 0, -kCell};
  spec.values = values;
  return spec;
}

std::vector<double> bilinear_values() {
  std::vector<double> values;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) values.push_back(bilinear_field(i, j));
  return values;
}

Raster written(const std::string& test, const RasterSpec& spec, const std::string& crs = "") {
  const std::string path = scratch(test) + "/bed.tif";
  write_geotiff(path, spec);
  return Raster::open(path, 1, crs);
}

TEST(RasterSampling, CellCentresGiveTheCellValues) {
  const Raster raster = written("centres", grid_spec(bilinear_values()));
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      const auto s = raster.sample(1005 + 10 * i, 5025 - 10 * j);
      ASSERT_EQ(s.status, SampleStatus::Value);
      EXPECT_EQ(s.value, bilinear_field(i, j)) << i << ", " << j;
    }
}

TEST(RasterSampling, BetweenCentresIsBilinear) {
  const Raster raster = written("bilinear", grid_spec(bilinear_values()));
  for (double x = 1005; x <= 1035; x += 2.5)
    for (double y = 5005; y <= 5025; y += 2.5) {
      const auto s = raster.sample(x, y);
      ASSERT_EQ(s.status, SampleStatus::Value);
      EXPECT_NEAR(s.value, bilinear_field(u_of(x), v_of(y)), 1e-13) << x << ", " << y;
    }
  // One point by hand, on values that are not bilinear: cells (1, 0), (2, 0), (1, 1), (2, 1)
  // hold 7, 1, 3, 11; (x, y) = (1018, 5021) is at fu = 0.3, fv = 0.4.
  std::vector<double> values(kColumns * kRows, 0.0);
  values[1] = 7, values[2] = 1, values[kColumns + 1] = 3, values[kColumns + 2] = 11;
  const Raster uneven = written("by_hand", grid_spec(values));
  const double expected = 0.7 * 0.6 * 7 + 0.3 * 0.6 * 1 + 0.7 * 0.4 * 3 + 0.3 * 0.4 * 11;
  EXPECT_NEAR(uneven.sample(1018, 5021).value, expected, 1e-13);
}

TEST(RasterSampling, WithinHalfACellOfTheEdgeTakesTheEdgeCells) {
  const Raster raster = written("edges", grid_spec(bilinear_values()));
  // West edge strip (x in [1000, 1005)): the values of column 0, interpolated along y.
  EXPECT_NEAR(raster.sample(1001, 5020).value, bilinear_field(0, v_of(5020)), 1e-13);
  // North edge strip: row 0, interpolated along x.
  EXPECT_NEAR(raster.sample(1012, 5029).value, bilinear_field(u_of(1012), 0), 1e-13);
  // The four corners of the raster: the corner cells' values.
  EXPECT_EQ(raster.sample(1000, 5030).value, bilinear_field(0, 0));
  EXPECT_EQ(raster.sample(1040, 5030).value, bilinear_field(3, 0));
  EXPECT_EQ(raster.sample(1000, 5000).value, bilinear_field(0, 2));
  EXPECT_EQ(raster.sample(1040, 5000).value, bilinear_field(3, 2));
}

TEST(RasterSampling, BeyondTheEdgeThereIsNoValue) {
  const Raster raster = written("outside", grid_spec(bilinear_values()));
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {999.999, 5020}, {1040.001, 5020}, {1020, 5030.001}, {1020, 4999.999}, {0, 0}}) {
    const auto s = raster.sample(x, y);
    EXPECT_EQ(s.status, SampleStatus::Outside) << x << ", " << y;
    EXPECT_TRUE(std::isnan(s.value));
    EXPECT_NE(raster.why_no_value(s, x, y).find("outside the raster, which covers x from 1000 to 1040 "
                                                "and y from 5000 to 5030"),
              std::string::npos)
        << raster.why_no_value(s, x, y);
  }
}

TEST(RasterSampling, NoDataCellsAreLeftOutAndTheWeightsRenormalised) {
  std::vector<double> values = bilinear_values();
  values[1] = -9999;  // cell (1, 0)
  RasterSpec spec = grid_spec(values);
  spec.no_data = -9999;
  const Raster raster = written("no_data", spec);
  // (1008, 5022): fu = 0.3, fv = 0.3 in the stencil of cells (0..1, 0..1); cell (1, 0) left out.
  const double w00 = 0.7 * 0.7, w01 = 0.7 * 0.3, w11 = 0.3 * 0.3;
  const double expected =
      (w00 * bilinear_field(0, 0) + w01 * bilinear_field(0, 1) + w11 * bilinear_field(1, 1)) /
      (w00 + w01 + w11);
  const auto s = raster.sample(1008, 5022);
  ASSERT_EQ(s.status, SampleStatus::Value);
  EXPECT_NEAR(s.value, expected, 1e-13);
  // At the centre of the no-data cell the valid cells weigh nothing.
  EXPECT_EQ(raster.sample(1015, 5025).status, SampleStatus::NoValidCell);
  // A NaN cell counts as no-data too.
  values[1] = std::nan("");
  const Raster with_nan = written("nan_cell", grid_spec(values));
  EXPECT_NEAR(with_nan.sample(1008, 5022).value, expected, 1e-13);
}

TEST(RasterSampling, AStencilOfNoDataHasNoValueAndSaysWhichCells) {
  std::vector<double> values = bilinear_values();
  for (int k : {1, 2, kColumns + 1, kColumns + 2}) values[k] = -1;
  RasterSpec spec = grid_spec(values);
  spec.no_data = -1;
  const Raster raster = written("no_data_stencil", spec);
  const auto s = raster.sample(1020, 5020);
  ASSERT_EQ(s.status, SampleStatus::NoValidCell);
  EXPECT_EQ(raster.why_no_value(s, 1020, 5020),
            "the point (1020, 5020) has no valid cell around it: the cells (column, row) (1, 0) "
            "to (2, 1), centres (1015, 5025) to (1025, 5015), that carry weight are no-data (-1)");
  // Next to it, a stencil with two valid cells (column 3) takes their renormalised mean.
  EXPECT_NEAR(raster.sample(1034, 5020).value,
              (0.9 * 0.5 * bilinear_field(3, 0) + 0.9 * 0.5 * bilinear_field(3, 1)) / 0.9, 1e-13);
}

/// GDAL's GeoTIFF driver takes a PixelIsPoint file's tie point as the first cell's centre: the
/// geotransform it reports is shifted by half a cell from the raw one
/// (GTIFF_POINT_GEO_IGNORE=TRUE reads the raw one).
TEST(RasterSampling, APixelIsPointGeoTiffHasItsCellCentresAtItsTiePoints) {
  const std::string path = scratch("pixel_is_point") + "/point.tif";
  RasterSpec spec = grid_spec(bilinear_values());
  spec.pixel_is_point = true;
  write_geotiff(path, spec);
  CPLSetConfigOption("GTIFF_POINT_GEO_IGNORE", "TRUE");
  double raw[6];
  {
    GDALDatasetUniquePtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER));
    ASSERT_TRUE(dataset);
    ASSERT_EQ(dataset->GetGeoTransform(raw), CE_None);
  }
  CPLSetConfigOption("GTIFF_POINT_GEO_IGNORE", nullptr);
  const Raster raster = Raster::open(path, 1, "");
  // The file's tie point (raw origin) is the centre of cell (0, 0).
  EXPECT_DOUBLE_EQ(raster.grid().x0 + 0.5 * kCell, raw[0]);
  EXPECT_DOUBLE_EQ(raster.grid().y0 - 0.5 * kCell, raw[3]);
  EXPECT_EQ(raster.sample(raw[0], raw[3]).value, bilinear_field(0, 0));
  EXPECT_EQ(raster.sample(raw[0] + 2 * kCell, raw[3] - kCell).value, bilinear_field(2, 1));
}

/// An ESRI ASCII grid given by its lower-left cell's centre (xllcenter) and one given by its
/// corner (xllcorner) put the same cells at the same places.
TEST(RasterSampling, AnAsciiGridByCentreOrCornerPutsTheCellsAlike) {
  const std::string folder = scratch("ascii");
  const std::string rows = "1 2 3 4\n5 6 7 8\n9 10 11 12\n";
  std::ofstream(folder + "/corner.asc") << "ncols 4\nnrows 3\nxllcorner 1000\nyllcorner 5000\n"
                                           "cellsize 10\nNODATA_value -9999\n" << rows;
  std::ofstream(folder + "/centre.asc") << "ncols 4\nnrows 3\nxllcenter 1005\nyllcenter 5005\n"
                                           "cellsize 10\nNODATA_value -9999\n" << rows;
  for (const char* name : {"/corner.asc", "/centre.asc"}) {
    const Raster raster = Raster::open(folder + name, 1, "EPSG:32633");
    EXPECT_EQ(raster.sample(1005, 5005).value, 9) << name;   // lower-left cell: last row, first
    EXPECT_EQ(raster.sample(1035, 5025).value, 4) << name;   // upper-right cell
    EXPECT_NEAR(raster.sample(1010, 5010).value, (9 + 10 + 5 + 6) / 4.0, 1e-13) << name;
    ASSERT_TRUE(raster.grid().no_data);
    EXPECT_EQ(*raster.grid().no_data, -9999);
  }
}

/// The message of the GisError `open` throws ("" when it does not throw).
std::string refusal(const std::string& path, int band = 1, const std::string& crs = "") {
  try {
    Raster::open(path, band, crs);
  } catch (const gis::GisError& error) {
    return error.what();
  }
  return "";
}

TEST(RasterFiles, EachBadFileIsRefusedWithItsReason) {
  const std::string folder = scratch("bad_rasters");
  EXPECT_NE(refusal(folder + "/missing.tif").find("cannot read raster " + folder + "/missing.tif"),
            std::string::npos);
  std::ofstream(folder + "/garbage.tif") << "this is not a raster";
  EXPECT_NE(refusal(folder + "/garbage.tif").find("cannot read raster"), std::string::npos);

  RasterSpec spec = grid_spec(bilinear_values());
  write_geotiff(folder + "/good.tif", spec);
  EXPECT_NE(refusal(folder + "/good.tif", 2).find("has 1 band, so no band 2"), std::string::npos);

  spec.geotransform = {kX0, kCell, 0.5, kY0, 0, -kCell};
  write_geotiff(folder + "/rotated.tif", spec);
  EXPECT_NE(refusal(folder + "/rotated.tif").find("rotated geotransform"), std::string::npos);

  spec.geotransform = {15, 0.01, 0, 47, 0, -0.01};
  spec.crs = "EPSG:4326";
  write_geotiff(folder + "/degrees.tif", spec);
  EXPECT_NE(refusal(folder + "/degrees.tif").find("is in EPSG:4326 (WGS 84), a geographic CRS"),
            std::string::npos)
      << refusal(folder + "/degrees.tif");

  spec.geotransform = {kX0, kCell, 0, kY0, 0, -kCell};
  spec.crs = "EPSG:2227";  // California zone 3, US survey feet
  write_geotiff(folder + "/feet.tif", spec);
  EXPECT_NE(refusal(folder + "/feet.tif").find("a projected CRS in US survey foot"), std::string::npos)
      << refusal(folder + "/feet.tif");

  spec.crs = "";
  write_geotiff(folder + "/no_crs.tif", spec);
  EXPECT_NE(refusal(folder + "/no_crs.tif").find("carries no coordinate reference system; declare"),
            std::string::npos);
  EXPECT_EQ(refusal(folder + "/no_crs.tif", 1, "EPSG:32633"), "");
  EXPECT_NE(refusal(folder + "/good.tif", 1, "EPSG:23700").find(
                "is in EPSG:32633 (WGS 84 / UTM zone 33N), but the case declares crs=\"EPSG:23700\""),
            std::string::npos)
      << refusal(folder + "/good.tif", 1, "EPSG:23700");
  EXPECT_NE(refusal(folder + "/no_crs.tif", 1, "EPSG:nonsense").find("is not a coordinate reference system"),
            std::string::npos);
}

}  // namespace
}  // namespace seiche::gis_test
