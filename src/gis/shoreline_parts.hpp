#pragma once
/// \file
/// \brief The steps of read_shoreline: choosing the feature, taking its polygon's rings, and
/// reprojecting them.
#include <ogrsf_frmts.h>

#include <string>

#include "seiche/gis/shoreline.hpp"

namespace seiche::gis {

struct ChosenFeature {
  OGRFeatureUniquePtr feature;
  std::string label;  ///< "feature 2", "the feature whose 'name' is 'Balaton' (feature 0)"
};

/// The feature `choice` picks in `layer` (`where` names the layer for messages).
ChosenFeature choose_feature(OGRLayer& layer, const std::string& where, const FeatureChoice& choice);

/// The rings of a Polygon (or of a MultiPolygon of one part), closing vertices dropped.
Shoreline polygon_rings(const OGRGeometry* geometry, const std::string& what);

/// Transforms every vertex of `shoreline` from `source` into `target` (x east, y north in both).
void reproject(Shoreline& shoreline, const Crs& source, const Crs& target, const std::string& path);

}  // namespace seiche::gis
