// Inside tests and shore distances of a lake given by rings, against a square lake with a square
// island whose answers are plain arithmetic.
#include "support/rings.hpp"

#include <gtest/gtest.h>

namespace seiche::test_support {
namespace {

const PolygonRing kShore = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};     // counter-clockwise
const PolygonRing kIsland = {{4, 4}, {4, 6}, {6, 6}, {6, 4}};        // clockwise

TEST(MetricRings, WaterIsInsideTheShoreAndOutsideTheIsland) {
  EXPECT_TRUE(inside_rings(kShore, {kIsland}, 1, 1));
  EXPECT_TRUE(inside_rings(kShore, {kIsland}, 3.9, 5));
  EXPECT_FALSE(inside_rings(kShore, {kIsland}, 5, 5));
  EXPECT_FALSE(inside_rings(kShore, {kIsland}, 11, 5));
  EXPECT_FALSE(inside_rings(kShore, {kIsland}, -1, -1));
  EXPECT_TRUE(inside_ring(kIsland, 5, 5));
}

TEST(MetricRings, ShoreDistanceIsTheNearestEdgeSignedByTheWater) {
  EXPECT_DOUBLE_EQ(signed_shore_distance(kShore, {kIsland}, 1, 5), 1.0);   // west shore
  EXPECT_DOUBLE_EQ(signed_shore_distance(kShore, {kIsland}, 3, 5), 1.0);   // the island
  EXPECT_DOUBLE_EQ(signed_shore_distance(kShore, {kIsland}, 2.5, 5), 1.5);
  EXPECT_DOUBLE_EQ(signed_shore_distance(kShore, {kIsland}, 5, 5), -1.0);  // on the island
  EXPECT_DOUBLE_EQ(signed_shore_distance(kShore, {kIsland}, 13, 14), -5.0);  // off the corner
}

}  // namespace
}  // namespace seiche::test_support
