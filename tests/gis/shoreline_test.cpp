// Shorelines read from GeoJSON, Shapefile and GeoPackage files made here: rings and islands,
// features by index and by attribute, layers, reprojection; and each choice that fails.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gis_files.hpp"
#include "seiche/gis/gis_error.hpp"
#include "seiche/gis/shoreline.hpp"

namespace seiche::gis_test {
namespace {

using gis::FeatureChoice;
using gis::read_shoreline;

const Ring kShore = {{0, 0}, {1000, 0}, {1000, 600}, {0, 600}};
const Ring kIsland = {{400, 200}, {600, 200}, {500, 400}};

PolygonFeature lake(const std::string& name, double scale = 1) {
  PolygonFeature feature{name, {}, {kIsland}};
  for (const auto& p : kShore) feature.outer.push_back({p[0] * scale, p[1] * scale});
  return feature;
}

std::string refusal(const std::string& path, const FeatureChoice& choice, const std::string& crs = "") {
  try {
    read_shoreline(path, choice, crs);
  } catch (const gis::GisError& error) {
    return error.what();
  }
  return "";
}

TEST(Shoreline, AGeoJsonPolygonGivesItsRingsWithoutTheClosingVertex) {
  const std::string path = scratch("geojson") + "/lake.geojson";
  write_polygons(path, "GeoJSON", "lake", {lake("Balaton")});
  const gis::Shoreline shore = read_shoreline(path, {}, "");
  EXPECT_EQ(shore.outer, kShore);
  ASSERT_EQ(shore.holes.size(), 1u);
  EXPECT_EQ(shore.holes[0], kIsland);
  EXPECT_EQ(shore.crs.label, "EPSG:32633 (WGS 84 / UTM zone 33N)");
}

TEST(Shoreline, AShapefileFeatureByIndex) {
  const std::string path = scratch("shapefile") + "/lakes.shp";
  write_polygons(path, "ESRI Shapefile", "lakes", {lake("a"), lake("b", 2), lake("c", 3)});
  FeatureChoice choice;
  choice.index = 1;
  const gis::Shoreline shore = read_shoreline(path, choice, "");
  EXPECT_EQ(shore.outer[2], (std::array<double, 2>{2000, 1200}));
  EXPECT_EQ(shore.feature, "feature 1 of layer 'lakes' of " + path);
  EXPECT_GE(shore.files.size(), 3u);  // .shp, .shx, .dbf (and .prj)
  choice.index = 3;
  EXPECT_NE(refusal(path, choice).find("holds 3 features (0 to 2), so there is no feature 3"),
            std::string::npos);
}

TEST(Shoreline, AGeoPackageFeatureByAttributeInANamedLayer) {
  const std::string path = scratch("gpkg") + "/lakes.gpkg";
  write_polygons(path, "GPKG", "lakes", {lake("Velence"), lake("Balaton", 2), lake("Velence", 3)});
  write_polygons(path, "GPKG", "rivers", {lake("Zala")}, "EPSG:32633", true);
  FeatureChoice choice;
  choice.layer = "lakes", choice.field = "name", choice.value = "Balaton";
  const gis::Shoreline shore = read_shoreline(path, choice, "");
  EXPECT_EQ(shore.outer[1], (std::array<double, 2>{2000, 0}));
  EXPECT_EQ(shore.feature, "the feature whose 'name' is 'Balaton' (feature 1) of layer 'lakes' of " + path);

  EXPECT_NE(refusal(path, {}).find("holds 2 layers ('lakes' or 'rivers'); choose one with layer="),
            std::string::npos) << refusal(path, {});
  choice.layer = "lake";
  EXPECT_NE(refusal(path, choice).find("has no layer 'lake'; did you mean 'lakes'?"), std::string::npos);
  choice.layer = "lakes", choice.value = "Tisza";
  EXPECT_NE(refusal(path, choice).find("has no feature whose 'name' is 'Tisza' (values: 'Velence', "
                                       "'Balaton' or 'Velence')"),
            std::string::npos) << refusal(path, choice);
  choice.value = "Velence";
  EXPECT_NE(refusal(path, choice).find("has 2 features whose 'name' is 'Velence' (features 0 and 2)"),
            std::string::npos) << refusal(path, choice);
  choice.field = "nmae";
  EXPECT_NE(refusal(path, choice).find("has no attribute field 'nmae'; did you mean 'name'?"),
            std::string::npos);
  choice = {};
  choice.layer = "lakes";
  EXPECT_NE(refusal(path, choice).find("holds 3 features; choose one with feature="), std::string::npos);
}

TEST(Shoreline, AnEmptyLayerAMultiPolygonAndALineAreRefusedOrTaken) {
  const std::string folder = scratch("geometries");
  write_polygons(folder + "/empty.gpkg", "GPKG", "nothing", {});
  EXPECT_NE(refusal(folder + "/empty.gpkg", {}).find("layer 'nothing' of " + folder +
                                                     "/empty.gpkg is empty: it holds no feature"),
            std::string::npos) << refusal(folder + "/empty.gpkg", {});
  PolygonFeature two = lake("twins");
  two.parts = 2;
  write_polygons(folder + "/two.geojson", "GeoJSON", "two", {two});
  EXPECT_NE(refusal(folder + "/two.geojson", {}).find("is a MultiPolygon of 2 polygons"), std::string::npos);
  PolygonFeature one = lake("single");
  write_polygons(folder + "/one.gpkg", "GPKG", "one", {one, two});
  FeatureChoice first;
  first.index = 0;
  EXPECT_EQ(read_shoreline(folder + "/one.gpkg", first, "").outer, kShore);  // a MultiPolygon layer
  EXPECT_NE(refusal(folder + "/missing.geojson", {}).find("cannot read vector file"), std::string::npos);
}

TEST(Shoreline, CoordinateSystemsAreCheckedOrDeclared) {
  const std::string folder = scratch("shore_crs");
  write_polygons(folder + "/none.geojson", "GeoJSON", "none", {lake("x")}, "");
  // GeoJSON without "crs" member is WGS 84 by the standard (RFC 7946): degrees.
  const std::string degrees = refusal(folder + "/none.geojson", {});
  EXPECT_NE(degrees.find("a geographic CRS"), std::string::npos) << degrees;
  write_polygons(folder + "/none.gpkg", "GPKG", "none", {lake("x")}, "");
  EXPECT_NE(refusal(folder + "/none.gpkg", {}).find("carries no coordinate reference system"),
            std::string::npos) << refusal(folder + "/none.gpkg", {});
  EXPECT_EQ(refusal(folder + "/none.gpkg", {}, "EPSG:32633"), "");
}

/// Vertices in degrees (EPSG:4326) reprojected into Web Mercator (EPSG:3857) against its closed
/// form: x = R lambda, y = R ln(tan(pi/4 + phi/2)), R = 6378137 m (EPSG guidance note 7-2).
TEST(Shoreline, RingsAreReprojectedIntoATargetCrs) {
  const std::string path = scratch("reproject") + "/degrees.gpkg";
  PolygonFeature feature{"deg", {{17.0, 46.5}, {18.0, 46.5}, {18.0, 47.0}, {17.0, 47.0}}, {}};
  write_polygons(path, "GPKG", "deg", {feature}, "EPSG:4326");
  const gis::Shoreline shore = read_shoreline(path, {}, "", gis::crs_from_user_text("EPSG:3857"));
  constexpr double R = 6378137.0, degree = std::numbers::pi / 180;
  ASSERT_EQ(shore.outer.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const double lambda = feature.outer[k][0] * degree, phi = feature.outer[k][1] * degree;
    EXPECT_NEAR(shore.outer[k][0], R * lambda, 1e-6);
    EXPECT_NEAR(shore.outer[k][1], R * std::log(std::tan(std::numbers::pi / 4 + phi / 2)), 1e-6);
  }
}

}  // namespace
}  // namespace seiche::gis_test
