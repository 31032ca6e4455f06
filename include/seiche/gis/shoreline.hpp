#pragma once
/// \file
/// \brief A shoreline read from a vector file through OGR (GeoJSON, Shapefile, GeoPackage,
/// anything GDAL reads): one polygon feature, its outer ring and its interior rings (islands),
/// each without the closing vertex that repeats the first.
///
///     FeatureChoice choice;
///     choice.field = "name", choice.value = "Balaton";
///     const Shoreline shore = read_shoreline("data/lakes.gpkg", choice, "");  // throws GisError
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "seiche/gis/crs.hpp"

namespace seiche::gis {

using Ring = std::vector<std::array<double, 2>>;

/// Which feature of which layer. Without a layer the file must hold one layer; without a feature
/// index or a field the layer must hold one feature.
struct FeatureChoice {
  std::string layer;                 ///< a layer's name ("" : the only one)
  std::optional<long long> index;    ///< the feature's position in the layer, from 0
  std::string field, value;          ///< or the one feature whose attribute `field` reads `value`
};

struct Shoreline {
  Ring outer;               ///< the outer ring, as in the file (either orientation)
  std::vector<Ring> holes;  ///< interior rings: islands
  Crs crs;                  ///< the CRS the rings are in (after any reprojection)
  std::string feature;      ///< for messages: "feature 2 of layer 'lakes'"
  std::vector<std::string> files;  ///< the files GDAL read (a shapefile's .shp, .shx, .dbf, .prj)
};

/// Reads the chosen polygon of the vector file at `path`. `declared_crs` (user text, may be
/// empty) is the CRS of a file that carries none. When `target` is not empty, the rings are
/// reprojected into it (OGRCoordinateTransformation); otherwise the file's CRS must be projected
/// in metres. Throws GisError naming the file (and the layers, features or fields to choose from).
Shoreline read_shoreline(const std::string& path, const FeatureChoice& choice,
                         const std::string& declared_crs, const Crs& target = {});

}  // namespace seiche::gis
