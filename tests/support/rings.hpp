#pragma once
/// \brief A lake given by polygon rings (a shoreline and its islands, as read from a GIS file):
/// inside tests and distances to the shore, for the lake measures and the grid reference. Free of
/// the solver's own polygon code, so that a measure does not share the solver's geometry.
#include <array>
#include <vector>

namespace seiche::test_support {

using RingPoint = std::array<double, 2>;
using PolygonRing = std::vector<RingPoint>;  ///< vertices in either orientation, not closed

/// \brief Even-odd (crossing-number) rule: a point is inside a ring when a ray from it crosses the
/// ring's edges an odd number of times (O'Rourke, Computational Geometry in C, sec. 7.4).
bool inside_ring(const PolygonRing& ring, double x, double y);

/// \brief Inside the outer ring and inside none of the holes: in the water.
bool inside_rings(const PolygonRing& outer, const std::vector<PolygonRing>& holes, double x,
                  double y);

/// \brief The distance from (x, y) to the nearest edge of the rings (outer and holes): positive
/// in the water, negative on land.
double signed_shore_distance(const PolygonRing& outer, const std::vector<PolygonRing>& holes,
                             double x, double y);

}  // namespace seiche::test_support
