#include "gis_files.hpp"

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <filesystem>
#include <stdexcept>

namespace seiche::gis_test {
namespace {

OGRSpatialReference srs_of(const std::string& crs) {
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(crs.c_str()) != OGRERR_NONE) throw std::runtime_error("bad crs " + crs);
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

OGRLinearRing closed_ring(const Ring& ring, double shift) {
  OGRLinearRing out;
  for (const auto& p : ring) out.addPoint(p[0] + shift, p[1]);
  out.closeRings();
  return out;
}

OGRPolygon polygon_of(const PolygonFeature& feature, double shift) {
  OGRPolygon polygon;
  OGRLinearRing outer = closed_ring(feature.outer, shift);
  polygon.addRing(&outer);
  for (const Ring& hole : feature.holes) {
    OGRLinearRing ring = closed_ring(hole, shift);
    polygon.addRing(&ring);
  }
  return polygon;
}

}  // namespace

void write_geotiff(const std::string& path, const RasterSpec& spec) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDatasetUniquePtr dataset(driver->Create(path.c_str(), spec.columns, spec.rows, 1, GDT_Float64, nullptr));
  if (!dataset) throw std::runtime_error("cannot create " + path);
  if (spec.pixel_is_point) dataset->SetMetadataItem(GDALMD_AREA_OR_POINT, GDALMD_AOP_POINT);
  double gt[6];
  for (int k = 0; k < 6; ++k) gt[k] = spec.geotransform[k];
  dataset->SetGeoTransform(gt);
  if (!spec.crs.empty()) {
    const OGRSpatialReference srs = srs_of(spec.crs);
    dataset->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = dataset->GetRasterBand(1);
  if (spec.no_data) band->SetNoDataValue(*spec.no_data);
  std::vector<double> values = spec.values;
  if (band->RasterIO(GF_Write, 0, 0, spec.columns, spec.rows, values.data(), spec.columns, spec.rows,
                     GDT_Float64, 0, 0, nullptr) != CE_None)
    throw std::runtime_error("cannot write " + path);
}

void write_polygons(const std::string& path, const std::string& driver_name, const std::string& layer_name,
                    const std::vector<PolygonFeature>& features, const std::string& crs, bool append) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driver_name.c_str());
  GDALDatasetUniquePtr dataset(
      append ? GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE)
             : driver->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!dataset) throw std::runtime_error("cannot create " + path);
  OGRSpatialReference srs;
  if (!crs.empty()) srs = srs_of(crs);
  bool multi = false;
  for (const PolygonFeature& feature : features) multi = multi || feature.parts > 1;
  OGRLayer* layer = dataset->CreateLayer(layer_name.c_str(), crs.empty() ? nullptr : &srs,
                                         multi ? wkbMultiPolygon : wkbPolygon, nullptr);
  if (!layer) throw std::runtime_error("cannot create layer " + layer_name);
  OGRFieldDefn name_field("name", OFTString);
  layer->CreateField(&name_field);
  for (const PolygonFeature& spec : features) {
    OGRFeature feature(layer->GetLayerDefn());
    feature.SetField("name", spec.name.c_str());
    if (spec.parts > 1) {
      OGRMultiPolygon parts;
      for (int k = 0; k < spec.parts; ++k) {
        OGRPolygon part = polygon_of(spec, 1e4 * k);
        parts.addGeometry(&part);
      }
      feature.SetGeometry(&parts);
    } else {
      OGRPolygon polygon = polygon_of(spec, 0.0);
      feature.SetGeometry(&polygon);
    }
    if (layer->CreateFeature(&feature) != OGRERR_NONE) throw std::runtime_error("cannot write a feature");
  }
}

std::string scratch(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(SEICHE_BINARY_DIR) / "test_scratch" / "gis" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

}  // namespace seiche::gis_test
