#pragma once
/// \file
/// \brief Small GIS files made by the tests themselves through GDAL's API (no binary files in
/// the repository): GeoTIFFs, ESRI ASCII grids, and polygon layers in GeoJSON, Shapefile and
/// GeoPackage files.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace seiche::gis_test {

/// A raster to write: row-major values (row 0 first, as in the file), the geotransform.
struct RasterSpec {
  int columns = 0, rows = 0;
  std::array<double, 6> geotransform{0, 1, 0, 0, 0, -1};
  std::vector<double> values;
  std::optional<double> no_data;
  std::string crs = "EPSG:32633";  ///< "" : none
  bool pixel_is_point = false;     ///< AREA_OR_POINT=Point
};

/// Writes `spec` as a GeoTIFF at `path` (Float64).
void write_geotiff(const std::string& path, const RasterSpec& spec);

using Ring = std::vector<std::array<double, 2>>;

struct PolygonFeature {
  std::string name;          ///< the 'name' attribute
  Ring outer;                ///< written closed (first vertex repeated at the end)
  std::vector<Ring> holes;
  int parts = 1;             ///< > 1: a MultiPolygon of `parts` copies shifted apart
};

/// Writes a layer `layer` of polygons (with a 'name' field) with OGR driver `driver`
/// ("GeoJSON", "ESRI Shapefile", "GPKG") at `path`; `append` adds the layer to an existing
/// GeoPackage. `crs` "" writes no CRS.
void write_polygons(const std::string& path, const std::string& driver, const std::string& layer,
                    const std::vector<PolygonFeature>& features, const std::string& crs = "EPSG:32633",
                    bool append = false);

/// A fresh empty folder under the build tree for one test.
std::string scratch(const std::string& name);

}  // namespace seiche::gis_test
