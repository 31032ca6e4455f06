// Lattice fill, row by row: for every lattice row (fixed y, z) the shape's extent along x is a set
// of half-open intervals, and the lattice points inside an interval follow in closed form. The
// count and the fill share that code, so they agree exactly.
#include "seiche/particles/lattice.hpp"

#include "seiche/core/polygon_rings.hpp"
#include "polygon_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <utility>

namespace seiche {
bool shape_bounding_box(const Shape& shape, int dimension, std::array<double, 3>& lower,
                        std::array<double, 3>& upper) {
  lower = upper = {0, 0, 0};
  switch (shape.kind) {
    case Shape::Kind::Box: lower = shape.lower; upper = shape.upper; return true;
    case Shape::Kind::Ellipse:
      for (int d = 0; d < dimension; ++d) {
        lower[d] = shape.centre[d] - shape.semi_axes[d];
        upper[d] = shape.centre[d] + shape.semi_axes[d];
      }
      return true;
    case Shape::Kind::Polygon:
      if (shape.vertices.empty()) return true;
      lower = {shape.vertices[0][0], shape.vertices[0][1], 0};
      upper = lower;
      for (const auto& vertex : shape.vertices)
        for (int d = 0; d < 2; ++d) {
          lower[d] = std::min(lower[d], vertex[d]);
          upper[d] = std::max(upper[d], vertex[d]);
        }
      return true;
    case Shape::Kind::Region: return false;
  }
  return false;
}

namespace {

using Interval = std::pair<double, double>;

/// The lattice of a set: anchor, spacing per axis, rows, and the x offset of each row.
struct Lattice {
  int dimension = 1;
  bool hexagonal = false;
  std::array<double, 3> lower{0, 0, 0}, upper{0, 0, 0};
  std::array<double, 3> spacing{0, 0, 0};
  std::array<long long, 3> count{1, 1, 1};  ///< points of the bounding box along each axis

  double coordinate(int axis, long long k) const {
    return lower[axis] + (static_cast<double>(k) + 0.5) * spacing[axis];
  }
  /// The fraction of dx by which points of row j sit from the row's lower bound.
  double row_offset(long long row) const {
    if (!hexagonal) return 0.5;
    return row % 2 == 0 ? 0.75 : 0.25;
  }
};

/// Points k >= 0 with (k + 1/2) spacing < extent: cell-centred points in [0, extent).
/// The 1e-9 keeps an extent that is a whole number of spacings (up to rounding) whole.
long long cells_along(double extent, double spacing) {
  if (!(extent > 0) || !(spacing > 0)) return 0;
  const double cells = std::ceil(extent / spacing - 0.5 - 1e-9);
  return cells < 0 ? 0 : static_cast<long long>(std::min(cells, 9.0e18));
}

/// The lattice's box: the shape's bounding box, the domain for a Region.
void bounding_box(const ParticleSet& set, int dimension, const std::array<double, 3>& domain_lower,
                  const std::array<double, 3>& domain_upper, std::array<double, 3>& lower,
                  std::array<double, 3>& upper) {
  if (!shape_bounding_box(set.shape, dimension, lower, upper)) {
    lower = domain_lower;
    upper = domain_upper;
  }
}

Lattice make_lattice(const ParticleSet& set, int dimension, const std::array<double, 3>& domain_lower,
                     const std::array<double, 3>& domain_upper) {
  Lattice lattice;
  lattice.dimension = dimension;
  lattice.hexagonal = set.lattice == "hexagonal" && dimension == 2;
  bounding_box(set, dimension, domain_lower, domain_upper, lattice.lower, lattice.upper);
  for (int d = 0; d < dimension; ++d) lattice.spacing[d] = set.spacing;
  // Hexagonal: rows sqrt(3)/2 dx apart, so the six nearest neighbours are all dx away.
  if (lattice.hexagonal) lattice.spacing[1] = set.spacing * std::numbers::sqrt3 / 2;
  for (int d = 0; d < dimension; ++d)
    lattice.count[d] = cells_along(lattice.upper[d] - lattice.lower[d], lattice.spacing[d]);
  return lattice;
}

/// The extent along x of the shape on the row through (y, z), as half-open intervals.
std::vector<Interval> row_intervals(const Shape& shape, int dimension, const Lattice& lattice,
                                    double y, double z) {
  switch (shape.kind) {
    case Shape::Kind::Box:
    case Shape::Kind::Region: return {{lattice.lower[0], lattice.upper[0]}};
    case Shape::Kind::Ellipse: {
      // (x-cx)^2/a^2 + (y-cy)^2/b^2 + (z-cz)^2/c^2 < 1, solved for x.
      double remaining = 1.0;
      if (dimension >= 2) remaining -= std::pow((y - shape.centre[1]) / shape.semi_axes[1], 2);
      if (dimension >= 3) remaining -= std::pow((z - shape.centre[2]) / shape.semi_axes[2], 2);
      if (!(remaining > 0)) return {};
      const double half_width = shape.semi_axes[0] * std::sqrt(remaining);
      return {{shape.centre[0] - half_width, shape.centre[0] + half_width}};
    }
    case Shape::Kind::Polygon: {
      // Even-odd rule over the outer ring and every hole: crossings of the row with the edges,
      // sorted, taken in pairs (between a hole's two crossings the row is on land). An edge counts
      // when one end is at or below the row and the other above, so a vertex on the row counts once.
      std::vector<double> crossings;
      const auto add_crossings = [&](const std::vector<std::array<double, 2>>& v) {
        for (std::size_t k = 0; k < v.size(); ++k) {
          const auto& a = v[k];
          const auto& b = v[(k + 1) % v.size()];
          if ((a[1] <= y) == (b[1] <= y)) continue;
          crossings.push_back(a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
        }
      };
      add_crossings(shape.vertices);
      for (const auto& hole : shape.holes) add_crossings(hole);
      std::sort(crossings.begin(), crossings.end());
      std::vector<Interval> intervals;
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2)
        intervals.emplace_back(crossings[k], crossings[k + 1]);
      return intervals;
    }
  }
  return {};
}

/// The lattice columns [first, last) of row `row` inside [x_begin, x_end).
std::pair<long long, long long> columns_in(const Lattice& lattice, long long row, const Interval& interval) {
  const double offset = lattice.row_offset(row);
  const double dx = lattice.spacing[0];
  const double first = std::ceil((interval.first - lattice.lower[0]) / dx - offset);
  const double last = std::ceil((interval.second - lattice.lower[0]) / dx - offset);
  const double columns = static_cast<double>(lattice.count[0]);
  const long long begin = static_cast<long long>(std::clamp(first, 0.0, columns));
  const long long end = static_cast<long long>(std::clamp(last, 0.0, columns));
  return {begin, std::max(begin, end)};
}

/// Calls visit(row_index, y_row, z_layer, y, z) for every lattice row.
template <class Visit>
void for_each_row(const Lattice& lattice, Visit&& visit) {
  const long long layers = lattice.dimension >= 3 ? lattice.count[2] : 1;
  const long long rows = lattice.dimension >= 2 ? lattice.count[1] : 1;
  for (long long layer = 0; layer < layers; ++layer) {
    const double z = lattice.dimension >= 3 ? lattice.coordinate(2, layer) : 0.0;
    for (long long row = 0; row < rows; ++row) {
      const double y = lattice.dimension >= 2 ? lattice.coordinate(1, row) : 0.0;
      visit(row, y, z);
    }
  }
}

/// The shape's length / area / volume (for the estimate of huge counts).
double shape_measure(const ParticleSet& set, int dimension, const Lattice& lattice) {
  const Shape& shape = set.shape;
  switch (shape.kind) {
    case Shape::Kind::Box:
    case Shape::Kind::Region: {
      double measure = 1;
      for (int d = 0; d < dimension; ++d) measure *= lattice.upper[d] - lattice.lower[d];
      return measure;
    }
    case Shape::Kind::Ellipse: {
      const double a = shape.semi_axes[0], b = shape.semi_axes[1], c = shape.semi_axes[2];
      if (dimension == 1) return 2 * a;
      if (dimension == 2) return std::numbers::pi * a * b;
      return 4.0 / 3.0 * std::numbers::pi * a * b * c;
    }
    case Shape::Kind::Polygon: {  // the outer ring's area less the holes'
      double area = std::abs(polygon_rings::twice_signed_area(shape.vertices)) / 2;
      for (const auto& hole : shape.holes) area -= std::abs(polygon_rings::twice_signed_area(hole)) / 2;
      return area;
    }
  }
  return 0;
}

std::size_t saturated(double count) {
  if (!(count >= 0)) return 0;
  if (count >= static_cast<double>(std::numeric_limits<std::size_t>::max()))
    return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(count);
}

/// Leaves out the lattice points nearer than ParticleSet::clearance to a polygon's edges (its
/// outer ring and its holes); keeps every point when the clearance is 0 or the shape is no polygon.
class ClearanceTest {
 public:
  explicit ClearanceTest(const ParticleSet& set) : clearance_(set.clearance) {
    if (clearance_ > 0 && set.shape.kind == Shape::Kind::Polygon) {
      index_ = std::make_unique<walls::PolygonIndex>(set.shape);
      index_->fit(clearance_);
    }
  }
  bool keeps(double x, double y) const {
    if (!index_) return true;
    const double point[2] = {x, y};
    return !index_->any_within(-1, point, clearance_);
  }
  bool filters() const { return index_ != nullptr; }

 private:
  double clearance_;
  std::unique_ptr<walls::PolygonIndex> index_;
};

bool usable(const ParticleSet& set, int dimension) {
  return set.spacing > 0 && std::isfinite(set.spacing) && dimension >= 1 && dimension <= 3 &&
         !(set.shape.kind == Shape::Kind::Polygon && (dimension != 2 || set.shape.vertices.size() < 3));
}

}  // namespace

double lattice_cell_measure(const ParticleSet& set, int dimension) {
  if (set.lattice == "hexagonal" && dimension == 2) return set.spacing * set.spacing * std::numbers::sqrt3 / 2;
  return std::pow(set.spacing, dimension);
}

std::size_t lattice_point_count(const ParticleSet& set, int dimension,
                                const std::array<double, 3>& domain_lower,
                                const std::array<double, 3>& domain_upper) {
  if (!usable(set, dimension)) return 0;
  const Lattice lattice = make_lattice(set, dimension, domain_lower, domain_upper);
  double rows = 1;
  for (int d = 1; d < dimension; ++d) rows *= static_cast<double>(lattice.count[d]);
  const bool whole_box = set.shape.kind == Shape::Kind::Box || set.shape.kind == Shape::Kind::Region;
  if (whole_box || rows > 1e7) {
    if (whole_box && !lattice.hexagonal) {
      double count = 1;
      for (int d = 0; d < dimension; ++d) count *= static_cast<double>(lattice.count[d]);
      return saturated(count);
    }
    if (rows > 1e7) return saturated(shape_measure(set, dimension, lattice) / lattice_cell_measure(set, dimension));
  }
  const ClearanceTest clearance(set);
  double total = 0;
  for_each_row(lattice, [&](long long row, double y, double z) {
    const double offset = lattice.row_offset(row);
    for (const Interval& interval : row_intervals(set.shape, dimension, lattice, y, z)) {
      const auto [begin, end] = columns_in(lattice, row, interval);
      if (!clearance.filters()) {
        total += static_cast<double>(end - begin);
        continue;
      }
      for (long long k = begin; k < end; ++k)
        total += clearance.keeps(lattice.lower[0] + (static_cast<double>(k) + offset) * lattice.spacing[0], y);
    }
  });
  return saturated(total);
}

namespace {
/// Whether `point` lies inside a Box, Ellipse or Polygon shape (a Region is tested later, by its
/// compiled expression, so every point counts as inside here).
bool inside_shape(const Shape& shape, int dimension, const LatticePoint& point) {
  switch (shape.kind) {
    case Shape::Kind::Box:
      for (int d = 0; d < dimension; ++d)
        if (point[d] < shape.lower[d] || point[d] >= shape.upper[d]) return false;
      return true;
    case Shape::Kind::Ellipse: {
      double sum = 0;
      for (int d = 0; d < dimension; ++d) {
        const double u = (point[d] - shape.centre[d]) / shape.semi_axes[d];
        sum += u * u;
      }
      return sum < 1;
    }
    case Shape::Kind::Polygon: {  // even-odd rule: inside the outer ring, outside every hole
      const polygon_rings::Point at{point[0], point[1]};
      if (!polygon_rings::inside_ring(shape.vertices, at)) return false;
      for (const auto& hole : shape.holes)
        if (polygon_rings::inside_ring(hole, at)) return false;
      return true;
    }
    case Shape::Kind::Region: return true;
  }
  return true;
}
}  // namespace

std::vector<LatticePoint> lattice_positions(const ParticleSet& set, int dimension,
                                            const std::array<double, 3>& domain_lower,
                                            const std::array<double, 3>& domain_upper) {
  std::vector<LatticePoint> points;
  if (!usable(set, dimension)) return points;
  const Lattice lattice = make_lattice(set, dimension, domain_lower, domain_upper);
  // Room for the points before the clearance filter (an upper bound that needs no index).
  ParticleSet unfiltered = set;
  unfiltered.clearance = 0;
  points.reserve(lattice_point_count(unfiltered, dimension, domain_lower, domain_upper));
  const ClearanceTest clearance(set);
  for_each_row(lattice, [&](long long row, double y, double z) {
    const double offset = lattice.row_offset(row);
    for (const Interval& interval : row_intervals(set.shape, dimension, lattice, y, z)) {
      const auto [begin, end] = columns_in(lattice, row, interval);
      for (long long k = begin; k < end; ++k) {
        const double x = lattice.lower[0] + (static_cast<double>(k) + offset) * lattice.spacing[0];
        if (clearance.keeps(x, y)) points.push_back({x, y, z});
      }
    }
  });
  if (set.jitter > 0) {
    // Uniform in [-jitter dx, +jitter dx) per coordinate; the top 53 bits of each 64-bit draw make
    // the double, so the sequence is the same on every platform (std:: distributions are not).
    std::mt19937_64 random(set.jitter_seed);
    const double amplitude = set.jitter * set.spacing;
    // A displacement that would carry a point out of its shape is not applied (the draws are
    // still made, so every other point's displacement stays the same).
    for (LatticePoint& point : points) {
      LatticePoint moved = point;
      for (int d = 0; d < dimension; ++d) {
        const double unit = static_cast<double>(random() >> 11) * 0x1.0p-53;
        moved[d] += (2 * unit - 1) * amplitude;
      }
      if (inside_shape(set.shape, dimension, moved)) point = moved;
    }
  }
  return points;
}

std::vector<LatticePoint> lattice_positions(const Model& model, std::size_t set_index) {
  return lattice_positions(model.particle_sets.at(set_index), model.dimension, model.domain_lower,
                           model.domain_upper);
}

}  // namespace seiche
