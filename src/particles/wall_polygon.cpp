/// \file
/// \brief The polygon wall (2D): a shoreline with islands. Each ring (the outer ring, each hole)
/// gives a real particle in the water within reach the mirror image through its closest point
/// of that ring; the edges hide pairs whose segment crosses land (docs/particles.md, "Polygon
/// walls").
#include <memory>
#include <string>

#include "polygon_index.hpp"
#include "seiche/core/polygon_rings.hpp"
#include "wall_registry_entries.hpp"

namespace seiche::walls {
namespace {

/// Reflections tried by confine before it gives up on a point (a point that one reflection
/// across the nearest edge does not bring back, e.g. beyond a sharp spit of land, gets another).
constexpr int max_reflections = 4;

class PolygonWall final : public ClosestPointWall {
 public:
  explicit PolygonWall(const Shape& shape) : index_(shape) {}

  int ring_count() const override { return index_.ring_count(); }
  void fit(double reach) override { index_.fit(reach); }

  bool surely_beyond(int ring, const double* point, double reach) const override {
    return !index_.any_within(ring, point, reach);
  }

  /// The indexed search within `reach`, then within boxes twice, four, ... 32 times as wide,
  /// then every edge. A wider box holds every edge nearer than its half-width, and each search
  /// keeps the nearest edge (the lowest index on a tie), so the answer is the one of the search
  /// over every edge. A candidate image's source in the skin band beyond `reach` (about one in
  /// ten of the particles near a long shore, every step) needs the second box only.
  WallPoint closest(int ring, const double* point, double reach) const override {
    RingPoint found = index_.nearest(ring, point, reach);
    for (double wider = 2.0 * reach; !found.found && wider <= 32.0 * reach; wider *= 2.0)
      found = index_.nearest(ring, point, wider);
    if (!found.found) found = index_.nearest_anywhere(ring, point);
    return signed_point(found, point);
  }

  /// Reflects a point on land across the nearest point of the boundary, x -> 2p - x, and its
  /// velocity by v -> v - 2 (v.n) n, until it is in the water (at most max_reflections times).
  bool confine(double* point, double* velocity) const override {
    bool moved = false;
    for (int k = 0; k < max_reflections && !index_.in_water(point); ++k) {
      const RingPoint nearest = index_.nearest_anywhere(-1, point);
      const double* n = nearest.normal;
      for (int a = 0; a < 2; ++a) point[a] = 2.0 * nearest.point[a] - point[a];
      if (velocity) {
        const double normal_speed = velocity[0] * n[0] + velocity[1] * n[1];
        for (int a = 0; a < 2; ++a) velocity[a] -= 2.0 * normal_speed * n[a];
      }
      moved = true;
    }
    return moved;
  }

  double signed_distance(const double* point) const override {
    return signed_point(index_.nearest_anywhere(-1, point), point).signed_distance;
  }

  const PolygonIndex* hiding_edges() const override { return &index_; }

 private:
  WallPoint signed_point(const RingPoint& found, const double* point) const {
    WallPoint result;
    for (int a = 0; a < 2; ++a) {
      result.point[a] = found.point[a];
      result.normal[a] = found.normal[a];
    }
    result.signed_distance = index_.in_water(point) ? -found.distance : found.distance;
    return result;
  }

  PolygonIndex index_;
};

}  // namespace

std::string polygon_wall_problem(const Shape& shape, int dimension) {
  if (dimension != 2)
    return "a <polygon> wall needs a 2D case (this one is " + std::to_string(dimension) + "D)";
  std::vector<polygon_rings::Ring> holes(shape.holes.begin(), shape.holes.end());
  const auto problems = polygon_rings::polygon_problems(shape.vertices, holes);
  return problems.empty() ? std::string() : problems.front().message;
}

void add_polygon_wall(const Shape& shape, int, WallParts& parts) {
  parts.walls.push_back(std::make_shared<PolygonWall>(shape));
}

/// Every ring's edges, the outer ring's and each hole's (an island's shore is a shore too).
void polygon_ray_crossings(const Shape& shape, const double* origin, const double* direction,
                           std::vector<double>& distances) {
  const polygon_rings::Point from{origin[0], origin[1]}, along{direction[0], direction[1]};
  polygon_rings::ray_crossings(shape.vertices, from, along, distances);
  for (const auto& hole : shape.holes) polygon_rings::ray_crossings(hole, from, along, distances);
}

}  // namespace seiche::walls
