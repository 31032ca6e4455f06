#pragma once
/// \file
/// \brief (internal) What a wall shape gives GhostBoundary: axis-aligned mirror planes (a box),
/// or a closest-point wall (an ellipse, a polygon with holes) made of rings, each of which gives
/// a real particle within reach the mirror image x' = 2p - x, p the ring's closest point,
/// L = I - 2 n n^T (boundary.hpp, docs/particles.md "Ghost particles").
#include <memory>
#include <vector>

namespace seiche::walls {

class PolygonIndex;

/// The plane x_axis = position; `inward` is +1 when the interior is x_axis > position.
struct Plane {
  int axis;
  double position;
  double inward;
};

/// The point of a ring closest to a query point.
struct WallPoint {
  double point[2];
  double normal[2];        ///< unit: the image's linear map is I - 2 n n^T
  double signed_distance;  ///< |x - p|, negative on the water side
};

class ClosestPointWall {
 public:
  virtual ~ClosestPointWall() = default;
  /// Closed curves that make images: an ellipse has one, a polygon 1 + its holes.
  virtual int ring_count() const = 0;
  /// Prepares whatever index the wall keeps for queries of about `reach`.
  virtual void fit(double reach) { (void)reach; }
  /// True when `point` is surely at least `reach` from ring `ring` (a cheap test: false does not
  /// say it is nearer). Image decisions ask it first, so it is part of the rule.
  virtual bool surely_beyond(int ring, const double* point, double reach) const = 0;
  /// The closest point of ring `ring` (`reach`: a hint where to look first).
  virtual WallPoint closest(int ring, const double* point, double reach) const = 0;
  /// Puts a point that left the water back in (reflected across the wall, its velocity, if
  /// given, with it); returns whether it moved.
  virtual bool confine(double* point, double* velocity) const = 0;
  /// Signed distance to the wall: negative in the water.
  virtual double signed_distance(const double* point) const = 0;
  /// The edges that hide pairs (a polygon's; docs/particles.md "Visibility"), or nullptr.
  virtual const PolygonIndex* hiding_edges() const { return nullptr; }
};

/// What the wall shapes of a case add up to.
struct WallParts {
  std::vector<Plane> planes;
  std::vector<std::shared_ptr<ClosestPointWall>> walls;
};

}  // namespace seiche::walls
