// Reading one polygon feature of a vector file through OGR (shoreline.hpp).
#include "seiche/gis/shoreline.hpp"

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include <memory>

#include "gdal_session.hpp"
#include "seiche/core/diagnostics.hpp"
#include "seiche/gis/gis_error.hpp"
#include "shoreline_parts.hpp"

namespace seiche::gis {
namespace {

OGRLayer* choose_layer(GDALDataset& dataset, const std::string& path, const std::string& wanted) {
  std::vector<std::string> names;
  for (int k = 0; k < dataset.GetLayerCount(); ++k) names.emplace_back(dataset.GetLayer(k)->GetName());
  if (names.empty()) throw GisError(path + " holds no layer (no vector data)");
  if (wanted.empty()) {
    if (names.size() == 1) return dataset.GetLayer(0);
    throw GisError(path + " holds " + std::to_string(names.size()) + " layers (" +
                   join_alternatives(names) + "); choose one with layer=\"...\"");
  }
  if (OGRLayer* layer = dataset.GetLayerByName(wanted.c_str())) return layer;
  std::string message = path + " has no layer '" + wanted + "'";
  if (const std::string close = closest_match(wanted, names); !close.empty())
    message += "; did you mean '" + close + "'?";
  throw GisError(message + " (its layers: " + join_alternatives(names) + ")");
}

/// GeoPackage layers without a CRS carry srs_id 0 ("undefined geographic") or -1 ("undefined
/// Cartesian"), OGC GeoPackage 1.3, requirement 11; GDAL reads them under these names.
bool is_undefined_placeholder(const OGRSpatialReference& srs) {
  const char* name = srs.GetName();
  return name && (std::string(name) == "Undefined geographic SRS" ||
                  std::string(name) == "Undefined Cartesian SRS");
}

}  // namespace

Shoreline read_shoreline(const std::string& path, const FeatureChoice& choice,
                         const std::string& declared_crs, const Crs& target) {
  QuietGdalErrors errors;
  GDALDatasetUniquePtr dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
  if (!dataset) throw GisError("cannot read vector file " + path + errors.last());
  OGRLayer* layer = choose_layer(*dataset, path, choice.layer);
  const std::string where = "layer '" + std::string(layer->GetName()) + "' of " + path;
  const ChosenFeature chosen = choose_feature(*layer, where, choice);
  Shoreline shoreline = polygon_rings(chosen.feature->GetGeometryRef(), chosen.label + " of " + where);
  shoreline.feature = chosen.label + " of " + where;

  const OGRSpatialReference* srs = layer->GetSpatialRef();
  Crs own;
  if (srs && !is_undefined_placeholder(*srs)) {
    char* wkt = nullptr;
    srs->exportToWkt(&wkt);
    own = crs_from_wkt(wkt ? wkt : "");
    CPLFree(wkt);
  }
  if (target.empty()) {
    shoreline.crs = effective_crs(path, own, declared_crs);
  } else {
    Crs source = own;
    if (!declared_crs.empty()) source = crs_from_user_text(declared_crs);
    if (!own.empty() && !same_crs(own, source))
      throw GisError(path + " is in " + own.label + ", but the case declares crs=\"" +
                     declared_crs + "\"; a declared CRS is for a file that carries none");
    if (source.empty())
      throw GisError(path + " carries no coordinate reference system; declare the one it is in "
                     "with crs=\"EPSG:...\" on the element that reads it");
    if (!same_crs(source, target)) reproject(shoreline, source, target, path);
    shoreline.crs = target;
  }
  char** list = dataset->GetFileList();
  for (char** name = list; name && *name; ++name) shoreline.files.emplace_back(*name);
  CSLDestroy(list);
  if (shoreline.files.empty()) shoreline.files.push_back(path);
  return shoreline;
}

}  // namespace seiche::gis
