#pragma once
/// \file
/// \brief A raster file read through GDAL (GeoTIFF, ESRI ASCII grid, anything GDAL reads): one
/// band, whole, into memory as doubles, with its geotransform, no-data value and CRS; sampled by
/// the rule of raster_grid.hpp.
///
///     const Raster bed = Raster::open("data/bed.tif", 1, "");   // throws GisError
///     const Sample s = bed.sample(x, y);
///     if (s.status != SampleStatus::Value) std::cerr << bed.why_no_value(s, x, y);
///
/// Pixel-is-point files: GDAL's GeoTIFF driver turns the geotransform of a file tagged
/// AREA_OR_POINT=Point (its tie point is the centre of the first cell) into the pixel-is-area
/// geotransform by a shift of half a cell, and the ESRI ASCII driver does the same for a grid
/// given by xllcenter / yllcenter: in both, the cell centres are where the file puts its points
/// (tests/gis/raster_test.cpp checks it for both).
#include <string>
#include <vector>

#include "seiche/gis/crs.hpp"
#include "seiche/gis/raster_grid.hpp"

namespace seiche::gis {

class Raster {
 public:
  /// Opens band `band` (from 1) of the raster at `path`. `declared_crs` (user text, may be
  /// empty) is the CRS of a file that carries none (effective_crs). Throws GisError when the
  /// file cannot be read, has no georeferencing or a rotated one, has no such band, or is not in
  /// a projected CRS in metres.
  static Raster open(const std::string& path, int band, const std::string& declared_crs);

  const std::string& path() const { return path_; }
  int band() const { return band_; }
  const RasterGrid& grid() const { return grid_; }
  const Crs& crs() const { return crs_; }
  /// The files GDAL read for it (the raster and side files such as a .prj or .aux.xml).
  const std::vector<std::string>& files() const { return files_; }

  Sample sample(double x, double y) const { return sample_grid(grid_, x, y); }
  /// Why `sample` (taken at (x, y)) has no value, in words: the raster's extent for a point
  /// outside, the no-data cells of the stencil otherwise.
  std::string why_no_value(const Sample& sample, double x, double y) const;

 private:
  std::string path_;
  int band_ = 1;
  RasterGrid grid_;
  Crs crs_;
  std::vector<std::string> files_;
};

}  // namespace seiche::gis
