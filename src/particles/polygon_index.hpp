#pragma once
/// \file
/// \brief (internal) The edges of a polygon with holes in a uniform grid of cells: nearest
/// points within a reach, "is this point in the water", and "does this segment meet an edge",
/// each looking only at the cells a query can touch.
///
/// Rings are stored with the water on the left of every edge (the outer ring counter-clockwise,
/// the holes clockwise), so an edge's outward normal (d_y, -d_x)/|d| points from the water to the
/// land. Edge ids are global: the outer ring's edges first, then each hole's, in the order written;
/// edge k of a ring runs from its vertex k to vertex k + 1. An edge is entered in every cell that
/// the bounding box of one of its pieces (at most a cell long) overlaps, so the cells within a
/// square around a point hold every edge that comes within that square.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "seiche/core/model.hpp"

namespace seiche::walls {

/// The point of a ring closest to a query point.
struct RingPoint {
  double point[2] = {0, 0};
  /// Unit normal of the image map L = I - 2 n n^T: the edge's outward normal when `point` is
  /// inside an edge, (point - query)/|point - query| when it is a vertex.
  double normal[2] = {0, 0};
  double distance = 0;
  /// The edges that hold `point` (one, or the two that meet at a vertex; -1 unused).
  int edges[2] = {-1, -1};
  bool found = false;
};

class PolygonIndex {
 public:
  explicit PolygonIndex(const Shape& polygon);

  /// Lays the cells out about `reach` wide (queries are exact for any width; this only sets
  /// how many cells and edges a query visits). Re-lays them only when `reach` is outside
  /// [width/2, 2 width].
  void fit(double reach);

  int ring_count() const { return static_cast<int>(ring_begin_.size()) - 1; }
  std::size_t edge_count() const { return edges_.size(); }

  /// The closest point of ring `ring` (-1: any ring) among its edges closer than `reach`
  /// (found = false when there is none). Ties go to the lowest edge id, so the answer does not
  /// depend on the cells.
  RingPoint nearest(int ring, const double* point, double reach) const;
  /// The closest point of ring `ring` (-1: any ring), however far (all its edges).
  RingPoint nearest_anywhere(int ring, const double* point) const;
  /// Whether an edge of ring `ring` (-1: any) is closer than `reach` to `point`.
  bool any_within(int ring, const double* point, double reach) const;
  /// Inside the outer ring and outside every hole (a point on an edge may go either way).
  bool in_water(const double* point) const;
  /// Whether the closed segment [a, b] meets an edge.
  bool segment_meets(const double* a, const double* b) const;

 private:
  struct Edge {
    double a[2], b[2];
    double outward[2];  ///< unit, from the water to the land
    int ring;
  };
  /// The point of edge e closest to `point` (a vertex exactly when it is an end).
  RingPoint closest_on_edge(int e, const double* point) const;
  /// Keeps `candidate` in `best` when it is closer (ties: the lower edge id).
  static void keep_closer(RingPoint& best, double& best_squared, int& best_edge,
                          const RingPoint& candidate, double squared, int edge);
  /// The edge before / after edge e on its ring.
  int previous_edge(int e) const;
  int next_edge(int e) const;
  /// Calls visit(edge) for the edges entered in the cells overlapping [low, high] (an edge may
  /// come more than once); stops when visit returns true, and returns whether it did.
  template <typename Visit>
  bool visit_box(const double* low, const double* high, Visit&& visit) const;
  int cell_coordinate(int axis, double value) const;
  void lay_out(double width);
  /// Whether each cell's centre is in the water, row by row (even-odd crossings of the row).
  void classify_cell_centres();

  std::vector<Edge> edges_;
  std::vector<int> ring_begin_;  ///< edges of ring r: [ring_begin_[r], ring_begin_[r + 1])
  double low_[2] = {0, 0}, high_[2] = {0, 0};  ///< the polygon's bounding box
  double origin_[2] = {0, 0}, width_ = 0;
  int cells_[2] = {0, 0};
  std::vector<std::uint32_t> cell_start_, cell_edges_;  ///< CSR: the edges of each cell
  std::vector<char> centre_in_water_;
};

}  // namespace seiche::walls
