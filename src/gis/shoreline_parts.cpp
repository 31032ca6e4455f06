// Feature choice, polygon rings and reprojection for read_shoreline (shoreline_parts.hpp).
#include "shoreline_parts.hpp"

#include <ogr_spatialref.h>

#include "seiche/core/diagnostics.hpp"
#include "seiche/gis/gis_error.hpp"

namespace seiche::gis {
namespace {

constexpr std::size_t kValuesListed = 10;

std::string features_word(long long count) {
  return std::to_string(count) + (count == 1 ? " feature" : " features");
}

std::vector<std::string> field_names(OGRLayer& layer) {
  std::vector<std::string> names;
  OGRFeatureDefn* definition = layer.GetLayerDefn();
  for (int k = 0; k < definition->GetFieldCount(); ++k)
    names.emplace_back(definition->GetFieldDefn(k)->GetNameRef());
  return names;
}

ChosenFeature by_attribute(OGRLayer& layer, const std::string& where, const FeatureChoice& choice) {
  const int field = layer.GetLayerDefn()->GetFieldIndex(choice.field.c_str());
  if (field < 0) {
    const std::vector<std::string> names = field_names(layer);
    std::string message = where + " has no attribute field '" + choice.field + "'";
    if (const std::string close = closest_match(choice.field, names); !close.empty())
      message += "; did you mean '" + close + "'?";
    throw GisError(message + (names.empty() ? " (it has no fields)"
                                            : " (its fields: " + join_alternatives(names) + ")"));
  }
  ChosenFeature chosen;
  std::vector<std::string> values;
  std::vector<long long> matches;
  long long index = 0;
  layer.ResetReading();
  for (OGRFeatureUniquePtr feature(layer.GetNextFeature()); feature;
       feature.reset(layer.GetNextFeature()), ++index) {
    const std::string value = feature->GetFieldAsString(field);
    if (values.size() < kValuesListed) values.push_back(value);
    if (value != choice.value) continue;
    matches.push_back(index);
    if (!chosen.feature) chosen.feature = std::move(feature);
  }
  const std::string what = "'" + choice.field + "' is '" + choice.value + "'";
  if (matches.empty())
    throw GisError(where + " has no feature whose " + what + " (values: " +
                   (values.empty() ? std::string("none, the layer is empty") : join_alternatives(values)) +
                   (index > static_cast<long long>(kValuesListed) ? ", ..." : "") + ")");
  if (matches.size() > 1)
    throw GisError(where + " has " + features_word(static_cast<long long>(matches.size())) +
                   " whose " + what + " (features " + std::to_string(matches[0]) + " and " +
                   std::to_string(matches[1]) + (matches.size() > 2 ? ", ..." : "") +
                   "); choose one with feature=\"N\" instead");
  chosen.label = "the feature whose " + what + " (feature " + std::to_string(matches[0]) + ")";
  return chosen;
}

}  // namespace

ChosenFeature choose_feature(OGRLayer& layer, const std::string& where, const FeatureChoice& choice) {
  if (!choice.field.empty()) return by_attribute(layer, where, choice);
  ChosenFeature chosen;
  long long count = 0;
  const long long wanted = choice.index.value_or(0);
  layer.ResetReading();
  for (OGRFeatureUniquePtr feature(layer.GetNextFeature()); feature;
       feature.reset(layer.GetNextFeature()), ++count)
    if (count == wanted) chosen.feature = std::move(feature);
  if (count == 0) throw GisError(where + " is empty: it holds no feature");
  if (!choice.index && count > 1)
    throw GisError(where + " holds " + features_word(count) + "; choose one with feature=\"N\" "
                   "(from 0) or with field=\"NAME\" value=\"...\"");
  if (!chosen.feature)
    throw GisError(where + " holds " + features_word(count) + " (0 to " +
                   std::to_string(count - 1) + "), so there is no feature " + std::to_string(wanted));
  chosen.label = "feature " + std::to_string(wanted);
  return chosen;
}

namespace {

Ring ring_points(const OGRLinearRing& ring, const std::string& what) {
  Ring points;
  for (int k = 0; k < ring.getNumPoints(); ++k) points.push_back({ring.getX(k), ring.getY(k)});
  if (points.size() > 1 && points.front() == points.back()) points.pop_back();  // closing vertex
  if (points.size() < 3)
    throw GisError(what + " has a ring of " + std::to_string(points.size()) +
                   " distinct vertices; a ring needs at least 3");
  return points;
}

}  // namespace

Shoreline polygon_rings(const OGRGeometry* geometry, const std::string& what) {
  if (geometry == nullptr || geometry->IsEmpty()) throw GisError(what + " has no geometry");
  const OGRwkbGeometryType type = wkbFlatten(geometry->getGeometryType());
  if (type == wkbMultiPolygon) {
    const OGRMultiPolygon* parts = geometry->toMultiPolygon();
    if (parts->getNumGeometries() != 1)
      throw GisError(what + " is a MultiPolygon of " + std::to_string(parts->getNumGeometries()) +
                     " polygons; Seiche reads one polygon: split it into one feature per polygon "
                     "(ogr2ogr -explodecollections) and choose one with feature=\"N\"");
    return polygon_rings(parts->getGeometryRef(0), what);
  }
  if (type != wkbPolygon)
    throw GisError(what + " is a " + std::string(OGRGeometryTypeToName(type)) +
                   ", not a Polygon: a shoreline is a polygon (its outer ring the shore, its "
                   "interior rings the islands)");
  const OGRPolygon* polygon = geometry->toPolygon();
  Shoreline shoreline;
  shoreline.outer = ring_points(*polygon->getExteriorRing(), what);
  for (int k = 0; k < polygon->getNumInteriorRings(); ++k)
    shoreline.holes.push_back(ring_points(*polygon->getInteriorRing(k), what));
  return shoreline;
}

void reproject(Shoreline& shoreline, const Crs& source, const Crs& target, const std::string& path) {
  OGRSpatialReference from, to;
  from.importFromWkt(source.wkt.c_str());
  to.importFromWkt(target.wkt.c_str());
  // x is east (or longitude), y north (or latitude), whatever axis order the CRS defines.
  from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  to.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation, void (*)(OGRCoordinateTransformation*)> transform(
      OGRCreateCoordinateTransformation(&from, &to), OGRCoordinateTransformation::DestroyCT);
  if (!transform)
    throw GisError("cannot transform " + path + " from " + source.label + " to " + target.label);
  const auto transform_ring = [&](Ring& ring) {
    std::vector<double> x, y;
    for (const auto& point : ring) x.push_back(point[0]), y.push_back(point[1]);
    if (!transform->Transform(static_cast<int>(ring.size()), x.data(), y.data()))
      throw GisError("cannot transform the vertices of " + path + " from " + source.label +
                     " to " + target.label);
    for (std::size_t k = 0; k < ring.size(); ++k) ring[k] = {x[k], y[k]};
  };
  transform_ring(shoreline.outer);
  for (Ring& hole : shoreline.holes) transform_ring(hole);
}

}  // namespace seiche::gis
