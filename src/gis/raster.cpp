// Reading a raster band through GDAL (raster.hpp), and the words for a point without a value.
#include "seiche/gis/raster.hpp"

#include <gdal_priv.h>

#include <cmath>
#include <sstream>

#include "gdal_session.hpp"
#include "seiche/gis/gis_error.hpp"

namespace seiche::gis {
namespace {

std::string number(double value) {
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

std::vector<std::string> file_list(GDALDataset& dataset, const std::string& path) {
  std::vector<std::string> files;
  char** list = dataset.GetFileList();
  for (char** name = list; name && *name; ++name) files.emplace_back(*name);
  CSLDestroy(list);
  if (files.empty()) files.push_back(path);
  return files;
}

/// The geotransform as origin and cell sizes; refuses a missing or rotated one.
void read_geotransform(GDALDataset& dataset, const std::string& path, RasterGrid& grid) {
  double gt[6];
  if (dataset.GetGeoTransform(gt) != CE_None)
    throw GisError(path + " has no geotransform: GDAL cannot tell where its cells lie");
  if (gt[2] != 0.0 || gt[4] != 0.0)
    throw GisError(path + " has a rotated geotransform (terms " + number(gt[2]) + ", " +
                   number(gt[4]) + "); Seiche reads north-up rasters only: warp it first, e.g. "
                   "gdalwarp " + path + " north_up.tif");
  if (!(gt[1] != 0.0) || !(gt[5] != 0.0) || !std::isfinite(gt[1] * gt[5] * gt[0] * gt[3]))
    throw GisError(path + " has a degenerate geotransform (cell size " + number(gt[1]) + " x " +
                   number(gt[5]) + ")");
  grid.x0 = gt[0], grid.dx = gt[1], grid.y0 = gt[3], grid.dy = gt[5];
}

}  // namespace

Raster Raster::open(const std::string& path, int band, const std::string& declared_crs) {
  QuietGdalErrors errors;
  GDALDatasetUniquePtr dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
  if (!dataset) throw GisError("cannot read raster " + path + errors.last());
  Raster raster;
  raster.path_ = path;
  raster.band_ = band;
  const int bands = dataset->GetRasterCount();
  if (band < 1 || band > bands)
    throw GisError(path + " has " + std::to_string(bands) + " band" + (bands == 1 ? "" : "s") +
                   ", so no band " + std::to_string(band) + " (bands count from 1)");
  read_geotransform(*dataset, path, raster.grid_);
  const OGRSpatialReference* srs = dataset->GetSpatialRef();
  const char* wkt = dataset->GetProjectionRef();
  raster.crs_ = effective_crs(path, srs && wkt ? crs_from_wkt(wkt) : Crs{}, declared_crs);

  GDALRasterBand* data = dataset->GetRasterBand(band);
  RasterGrid& grid = raster.grid_;
  grid.columns = dataset->GetRasterXSize();
  grid.rows = dataset->GetRasterYSize();
  int has_no_data = 0;
  const double no_data = data->GetNoDataValue(&has_no_data);
  if (has_no_data) grid.no_data = no_data;
  grid.values.resize(static_cast<std::size_t>(grid.columns) * grid.rows);
  if (data->RasterIO(GF_Read, 0, 0, grid.columns, grid.rows, grid.values.data(), grid.columns,
                     grid.rows, GDT_Float64, 0, 0, nullptr) != CE_None)
    throw GisError("cannot read band " + std::to_string(band) + " of " + path + errors.last());
  raster.files_ = file_list(*dataset, path);
  return raster;
}

std::string Raster::why_no_value(const Sample& sample, double x, double y) const {
  const RasterGrid& g = grid_;
  std::ostringstream text;
  text.precision(10);
  text << "the point (" << x << ", " << y << ") ";
  if (sample.status == SampleStatus::Outside) {
    const double x1 = g.x0 + g.columns * g.dx, y1 = g.y0 + g.rows * g.dy;
    text << "lies outside the raster, which covers x from " << std::min(g.x0, x1) << " to "
         << std::max(g.x0, x1) << " and y from " << std::min(g.y0, y1) << " to "
         << std::max(g.y0, y1);
    return text.str();
  }
  const std::array<double, 2> first = g.centre(sample.column, sample.row);
  const std::array<double, 2> last =
      g.centre(sample.column + sample.width - 1, sample.row + sample.height - 1);
  text << "has no valid cell around it: the cells (column, row) (" << sample.column << ", "
       << sample.row << ") to (" << sample.column + sample.width - 1 << ", "
       << sample.row + sample.height - 1 << "), centres (" << first[0] << ", " << first[1]
       << ") to (" << last[0] << ", " << last[1] << "), that carry weight are no-data";
  if (g.no_data) text << " (" << *g.no_data << ")";
  return text.str();
}

}  // namespace seiche::gis
