/// \file
/// \brief The cell index of a polygon's edges (polygon_index.hpp).
#include "polygon_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seiche/core/polygon_rings.hpp"

namespace seiche::walls {
namespace {

/// At most this many cells (the width grows instead): a very fine reach over a large polygon.
constexpr double max_cells = 4.0e6;

/// (b - a) x (c - a): > 0 when c is left of the line a -> b.
double orientation(const double* a, const double* b, const double* c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// Whether the segment [c, p] crosses edge [a, b], counting an edge end on the line c-p as
/// lying on its negative side (so two edges that share such a vertex count as one crossing or
/// none, and the parity of crossings of a closed ring is right).
bool crosses_for_parity(const double* c, const double* p, const double* a, const double* b) {
  if ((orientation(c, p, a) > 0) == (orientation(c, p, b) > 0)) return false;
  return (orientation(a, b, c) > 0) != (orientation(a, b, p) > 0);
}

}  // namespace

PolygonIndex::PolygonIndex(const Shape& polygon) {
  std::vector<polygon_rings::Ring> rings = {polygon.vertices};
  rings.insert(rings.end(), polygon.holes.begin(), polygon.holes.end());
  low_[0] = low_[1] = std::numeric_limits<double>::infinity();
  high_[0] = high_[1] = -low_[0];
  for (std::size_t r = 0; r < rings.size(); ++r) {
    polygon_rings::Ring ring = rings[r];
    // The water on the left: the outer ring counter-clockwise, a hole clockwise.
    const bool counter_clockwise = polygon_rings::twice_signed_area(ring) > 0;
    if (counter_clockwise != (r == 0)) std::reverse(ring.begin(), ring.end());
    ring_begin_.push_back(static_cast<int>(edges_.size()));
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const auto& a = ring[k];
      const auto& b = ring[(k + 1) % ring.size()];
      const double dx = b[0] - a[0], dy = b[1] - a[1], length = std::hypot(dx, dy);
      edges_.push_back({{a[0], a[1]}, {b[0], b[1]}, {dy / length, -dx / length}, static_cast<int>(r)});
      for (int axis = 0; axis < 2; ++axis) {
        low_[axis] = std::min(low_[axis], a[axis]);
        high_[axis] = std::max(high_[axis], a[axis]);
      }
    }
  }
  ring_begin_.push_back(static_cast<int>(edges_.size()));
  lay_out(std::max(high_[0] - low_[0], high_[1] - low_[1]) / 16);
}

void PolygonIndex::fit(double reach) {
  if (reach > 0 && std::isfinite(reach) && (reach < width_ / 2 || reach > 2 * width_)) lay_out(reach);
}

void PolygonIndex::lay_out(double width) {
  const double extent[2] = {high_[0] - low_[0], high_[1] - low_[1]};
  width = std::max(width, std::sqrt(extent[0] * extent[1] / max_cells));
  width = std::max(width, 1e-9 * std::max(extent[0], extent[1]));
  width_ = width;
  for (int axis = 0; axis < 2; ++axis) {
    cells_[axis] = static_cast<int>(std::floor(extent[axis] / width)) + 2;
    origin_[axis] = low_[axis] - (cells_[axis] * width - extent[axis]) / 2;
  }
  // Every piece of an edge at most a cell long goes into the cells its bounding box overlaps.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;  // (cell, edge)
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Edge& edge = edges_[e];
    const double length = std::hypot(edge.b[0] - edge.a[0], edge.b[1] - edge.a[1]);
    const int pieces = static_cast<int>(std::ceil(length / width)) + 1;
    for (int k = 0; k < pieces; ++k) {
      double from[2], to[2];
      for (int axis = 0; axis < 2; ++axis) {
        from[axis] = edge.a[axis] + (edge.b[axis] - edge.a[axis]) * k / pieces;
        to[axis] = edge.a[axis] + (edge.b[axis] - edge.a[axis]) * (k + 1) / pieces;
      }
      if (k + 1 == pieces) std::copy(edge.b, edge.b + 2, to);
      const int x0 = cell_coordinate(0, std::min(from[0], to[0])), x1 = cell_coordinate(0, std::max(from[0], to[0]));
      const int y0 = cell_coordinate(1, std::min(from[1], to[1])), y1 = cell_coordinate(1, std::max(from[1], to[1]));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          entries.emplace_back(static_cast<std::uint32_t>(y * cells_[0] + x), static_cast<std::uint32_t>(e));
    }
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  const std::size_t cell_count = static_cast<std::size_t>(cells_[0]) * cells_[1];
  cell_start_.assign(cell_count + 1, 0);
  cell_edges_.resize(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    ++cell_start_[entries[k].first + 1];
    cell_edges_[k] = entries[k].second;
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  classify_cell_centres();
}

void PolygonIndex::classify_cell_centres() {
  centre_in_water_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1], 0);
  std::vector<double> crossings;
  for (int y = 0; y < cells_[1]; ++y) {
    const double row = origin_[1] + (y + 0.5) * width_;
    crossings.clear();
    for (const Edge& edge : edges_)  // the lattice fill's rule: one end at or below, one above
      if ((edge.a[1] <= row) != (edge.b[1] <= row))
        crossings.push_back(edge.a[0] + (row - edge.a[1]) * (edge.b[0] - edge.a[0]) / (edge.b[1] - edge.a[1]));
    std::sort(crossings.begin(), crossings.end());
    std::size_t passed = 0;
    for (int x = 0; x < cells_[0]; ++x) {
      const double column = origin_[0] + (x + 0.5) * width_;
      while (passed < crossings.size() && crossings[passed] < column) ++passed;
      centre_in_water_[static_cast<std::size_t>(y) * cells_[0] + x] = passed % 2 == 1 ? 1 : 0;
    }
  }
}

int PolygonIndex::cell_coordinate(int axis, double value) const {
  const double cell = std::floor((value - origin_[axis]) / width_);
  if (!(cell >= 0)) return 0;  // below, or NaN
  return cell >= cells_[axis] - 1 ? cells_[axis] - 1 : static_cast<int>(cell);
}

template <typename Visit>
bool PolygonIndex::visit_box(const double* low, const double* high, Visit&& visit) const {
  const int x0 = cell_coordinate(0, low[0]), x1 = cell_coordinate(0, high[0]);
  const int y0 = cell_coordinate(1, low[1]), y1 = cell_coordinate(1, high[1]);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t cell = static_cast<std::size_t>(y) * cells_[0] + x;
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
        if (visit(static_cast<int>(cell_edges_[k]))) return true;
    }
  return false;
}

int PolygonIndex::previous_edge(int e) const {
  const int ring = edges_[e].ring;
  return e == ring_begin_[ring] ? ring_begin_[ring + 1] - 1 : e - 1;
}

int PolygonIndex::next_edge(int e) const {
  const int ring = edges_[e].ring;
  return e + 1 == ring_begin_[ring + 1] ? ring_begin_[ring] : e + 1;
}

RingPoint PolygonIndex::closest_on_edge(int e, const double* point) const {
  const Edge& edge = edges_[e];
  const double d[2] = {edge.b[0] - edge.a[0], edge.b[1] - edge.a[1]};
  // The foot of the perpendicular, a + t d with t = (x - a).d / d.d, clamped to the edge; an end
  // is taken exactly, so two edges that meet at a vertex give the same point.
  const double t = ((point[0] - edge.a[0]) * d[0] + (point[1] - edge.a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
  RingPoint result;
  result.found = true;
  if (t > 0 && t < 1) {
    for (int axis = 0; axis < 2; ++axis) {
      result.point[axis] = edge.a[axis] + t * d[axis];
      result.normal[axis] = edge.outward[axis];
    }
    result.edges[0] = e;
  } else {
    const double* corner = t <= 0 ? edge.a : edge.b;
    std::copy(corner, corner + 2, result.point);
    result.edges[0] = t <= 0 ? previous_edge(e) : e;
    result.edges[1] = t <= 0 ? e : next_edge(e);
  }
  const double to[2] = {result.point[0] - point[0], result.point[1] - point[1]};
  result.distance = std::sqrt(to[0] * to[0] + to[1] * to[1]);
  if (result.edges[1] >= 0) {  // a vertex: n = (p - x)/|p - x|, or the edge's normal on the wall
    for (int axis = 0; axis < 2; ++axis)
      result.normal[axis] = result.distance > 0 ? to[axis] / result.distance : edge.outward[axis];
  }
  return result;
}

void PolygonIndex::keep_closer(RingPoint& best, double& best_squared, int& best_edge,
                               const RingPoint& candidate, double squared, int edge) {
  if (squared < best_squared || (squared == best_squared && edge < best_edge)) {
    best = candidate;
    best_squared = squared;
    best_edge = edge;
  }
}

RingPoint PolygonIndex::nearest(int ring, const double* point, double reach) const {
  RingPoint best;
  double best_squared = reach * reach;
  int best_edge = std::numeric_limits<int>::max();
  const double low[2] = {point[0] - reach, point[1] - reach};
  const double high[2] = {point[0] + reach, point[1] + reach};
  visit_box(low, high, [&](int e) {
    if (ring >= 0 && edges_[e].ring != ring) return false;
    const RingPoint candidate = closest_on_edge(e, point);
    keep_closer(best, best_squared, best_edge, candidate, candidate.distance * candidate.distance, e);
    return false;
  });
  if (!(best.distance < reach)) best.found = false;
  return best;
}

RingPoint PolygonIndex::nearest_anywhere(int ring, const double* point) const {
  RingPoint best;
  double best_squared = std::numeric_limits<double>::infinity();
  int best_edge = std::numeric_limits<int>::max();
  const int first = ring >= 0 ? ring_begin_[ring] : 0;
  const int last = ring >= 0 ? ring_begin_[ring + 1] : static_cast<int>(edges_.size());
  for (int e = first; e < last; ++e) {
    const RingPoint candidate = closest_on_edge(e, point);
    keep_closer(best, best_squared, best_edge, candidate, candidate.distance * candidate.distance, e);
  }
  return best;
}

bool PolygonIndex::any_within(int ring, const double* point, double reach) const {
  const double low[2] = {point[0] - reach, point[1] - reach};
  const double high[2] = {point[0] + reach, point[1] + reach};
  return visit_box(low, high, [&](int e) {
    return (ring < 0 || edges_[e].ring == ring) && closest_on_edge(e, point).distance < reach;
  });
}

bool PolygonIndex::in_water(const double* point) const {
  for (int axis = 0; axis < 2; ++axis)
    if (!(point[axis] >= low_[axis] && point[axis] <= high_[axis])) return false;
  // The cell centre's answer, flipped by every edge the segment centre -> point crosses (the
  // segment stays in the cell, so only the cell's edges can cross it).
  const int x = cell_coordinate(0, point[0]), y = cell_coordinate(1, point[1]);
  const std::size_t cell = static_cast<std::size_t>(y) * cells_[0] + x;
  const double centre[2] = {origin_[0] + (x + 0.5) * width_, origin_[1] + (y + 0.5) * width_};
  bool inside = centre_in_water_[cell] != 0;
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const Edge& edge = edges_[cell_edges_[k]];
    if (crosses_for_parity(centre, point, edge.a, edge.b)) inside = !inside;
  }
  return inside;
}

bool PolygonIndex::segment_meets(const double* a, const double* b) const {
  const double low[2] = {std::min(a[0], b[0]), std::min(a[1], b[1])};
  const double high[2] = {std::max(a[0], b[0]), std::max(a[1], b[1])};
  const polygon_rings::Point from{a[0], a[1]}, to{b[0], b[1]};
  return visit_box(low, high, [&](int e) {
    const Edge& edge = edges_[e];
    return polygon_rings::segments_meet(from, to, {edge.a[0], edge.a[1]}, {edge.b[0], edge.b[1]})
        .has_value();
  });
}

}  // namespace seiche::walls
