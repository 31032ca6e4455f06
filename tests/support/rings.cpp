#include "support/rings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seiche::test_support {
namespace {

double distance_to_segment(const RingPoint& a, const RingPoint& b, double x, double y) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double length2 = ex * ex + ey * ey;
  const double t =
      length2 > 0 ? std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(x - a[0] - t * ex, y - a[1] - t * ey);
}

double distance_to_ring(const PolygonRing& ring, double x, double y) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < ring.size(); ++k)
    nearest = std::min(nearest, distance_to_segment(ring[k], ring[(k + 1) % ring.size()], x, y));
  return nearest;
}

}  // namespace

bool inside_ring(const PolygonRing& ring, double x, double y) {
  bool inside = false;
  for (std::size_t k = 0, previous = ring.size() - 1; k < ring.size(); previous = k++) {
    const RingPoint &a = ring[k], &b = ring[previous];
    // The edge straddles the horizontal line through y (half-open, so a vertex counts once), and
    // crosses it east of x.
    if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
      inside = !inside;
  }
  return inside;
}

bool inside_rings(const PolygonRing& outer, const std::vector<PolygonRing>& holes, double x,
                  double y) {
  if (!inside_ring(outer, x, y)) return false;
  return std::none_of(holes.begin(), holes.end(),
                      [&](const PolygonRing& hole) { return inside_ring(hole, x, y); });
}

double signed_shore_distance(const PolygonRing& outer, const std::vector<PolygonRing>& holes,
                             double x, double y) {
  double nearest = distance_to_ring(outer, x, y);
  for (const PolygonRing& hole : holes) nearest = std::min(nearest, distance_to_ring(hole, x, y));
  return inside_rings(outer, holes, x, y) ? nearest : -nearest;
}

}  // namespace seiche::test_support
