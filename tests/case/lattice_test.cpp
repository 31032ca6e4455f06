// Lattice fill: exact counts for boxes, ellipse and polygon counts against brute force and
// against area / dx^2 within the boundary-layer bound, hexagonal geometry, jitter.
#include "seiche/particles/lattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seiche/case/case_reader.hpp"

namespace seiche {
namespace {

ParticleSet box_set(int dimension, double lower, double upper, double spacing) {
  ParticleSet set;
  set.spacing = spacing;
  set.shape.kind = Shape::Kind::Box;
  for (int d = 0; d < dimension; ++d) {
    set.shape.lower[d] = lower;
    set.shape.upper[d] = upper;
  }
  return set;
}

const std::array<double, 3> wide_lower{-1e4, -1e4, -1e4}, wide_upper{1e4, 1e4, 1e4};

TEST(LatticeBox, HoldsExactlyNPointsPerAxisInEveryDimension) {
  for (int dimension = 1; dimension <= 3; ++dimension) {
    for (const auto& [length, n] : std::vector<std::pair<double, int>>{{0.3, 3}, {2.0, 100}, {2000.0, 37}, {1.0, 7}}) {
      if (dimension == 3 && n > 40) continue;  // keep the test fast
      const ParticleSet set = box_set(dimension, 0, length, length / n);
      const auto points = lattice_positions(set, dimension, wide_lower, wide_upper);
      const std::size_t expected = static_cast<std::size_t>(std::pow(n, dimension));
      EXPECT_EQ(points.size(), expected) << "d=" << dimension << " L=" << length << " N=" << n;
      EXPECT_EQ(lattice_point_count(set, dimension, wide_lower, wide_upper), expected);
    }
  }
}

TEST(LatticeBox, PointsAreCellCentred) {
  const ParticleSet set = box_set(2, -1.0, 1.0, 0.5);
  const auto points = lattice_positions(set, 2, wide_lower, wide_upper);
  ASSERT_EQ(points.size(), 16u);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double expected_x = -1.0 + (static_cast<double>(k % 4) + 0.5) * 0.5;  // x fastest
    const double expected_y = -1.0 + (static_cast<double>(k / 4) + 0.5) * 0.5;
    EXPECT_DOUBLE_EQ(points[k][0], expected_x);
    EXPECT_DOUBLE_EQ(points[k][1], expected_y);
    EXPECT_EQ(points[k][2], 0.0);
  }
}

TEST(LatticeBox, PartialCellIsFilledOnlyWhenItsCentreIsInside) {
  // [0, 1.04] with dx = 0.1: centres 0.05 ... 0.95 and 1.05 > 1.04, so 10; [0, 1.06]: 11.
  EXPECT_EQ(lattice_positions(box_set(1, 0, 1.04, 0.1), 1, wide_lower, wide_upper).size(), 10u);
  EXPECT_EQ(lattice_positions(box_set(1, 0, 1.06, 0.1), 1, wide_lower, wide_upper).size(), 11u);
}

ParticleSet ellipse_set(int dimension, std::array<double, 3> centre, std::array<double, 3> axes,
                        double spacing) {
  ParticleSet set;
  set.spacing = spacing;
  set.shape.kind = Shape::Kind::Ellipse;
  set.shape.centre = centre;
  set.shape.semi_axes = axes;
  (void)dimension;
  return set;
}

/// Counts the square-lattice points of the bounding box strictly inside the ellipse, one by one.
std::size_t brute_force_ellipse_count(const ParticleSet& set, int dimension) {
  const auto& c = set.shape.centre;
  const auto& a = set.shape.semi_axes;
  const double dx = set.spacing;
  std::array<long long, 3> n{1, 1, 1};
  for (int d = 0; d < dimension; ++d) n[d] = static_cast<long long>(std::ceil(2 * a[d] / dx - 0.5));
  std::size_t count = 0;
  for (long long k = 0; k < n[2]; ++k)
    for (long long j = 0; j < n[1]; ++j)
      for (long long i = 0; i < n[0]; ++i) {
        const long long index[3] = {i, j, k};
        double sum = 0;
        for (int d = 0; d < dimension; ++d) {
          const double x = c[d] - a[d] + (static_cast<double>(index[d]) + 0.5) * dx;
          sum += std::pow((x - c[d]) / a[d], 2);
        }
        if (sum < 1) ++count;
      }
  return count;
}

TEST(LatticeEllipse, CountEqualsBruteForceAndAreaWithinBoundaryLayer) {
  for (const double dx : {50.0, 20.0, 7.3}) {
    const ParticleSet set = ellipse_set(2, {3.1, -2.7, 0}, {700.3, 1250.2, 0}, dx);
    const auto points = lattice_positions(set, 2, wide_lower, wide_upper);
    EXPECT_EQ(points.size(), brute_force_ellipse_count(set, 2)) << "dx=" << dx;
    EXPECT_EQ(points.size(), lattice_point_count(set, 2, wide_lower, wide_upper));
    // |N - A/dx^2| <= P/dx: only the cells the boundary crosses can be miscounted
    // (P by Ramanujan's approximation of the ellipse perimeter).
    const double a = 700.3, b = 1250.2;
    const double area = std::numbers::pi * a * b;
    const double h = std::pow((a - b) / (a + b), 2);
    const double perimeter = std::numbers::pi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
    EXPECT_LE(std::abs(static_cast<double>(points.size()) - area / (dx * dx)), perimeter / dx) << "dx=" << dx;
    for (const auto& p : points)
      EXPECT_LT(std::pow((p[0] - 3.1) / a, 2) + std::pow((p[1] + 2.7) / b, 2), 1.0);
  }
}

TEST(LatticeEllipse, IntervalIn1DAndEllipsoidIn3DMatchBruteForce) {
  const ParticleSet interval = ellipse_set(1, {0.37, 0, 0}, {10.1, 0, 0}, 0.7);
  EXPECT_EQ(lattice_positions(interval, 1, wide_lower, wide_upper).size(),
            brute_force_ellipse_count(interval, 1));
  const ParticleSet ellipsoid = ellipse_set(3, {0.1, 0.2, -0.3}, {3.3, 2.1, 1.7}, 0.25);
  const auto points = lattice_positions(ellipsoid, 3, wide_lower, wide_upper);
  EXPECT_EQ(points.size(), brute_force_ellipse_count(ellipsoid, 3));
  const double volume = 4.0 / 3.0 * std::numbers::pi * 3.3 * 2.1 * 1.7;
  EXPECT_NEAR(static_cast<double>(points.size()) * std::pow(0.25, 3), volume, 0.05 * volume);
}

TEST(LatticeHexagonal, NearestNeighboursAreOneSpacingApartAndRowsAreFull) {
  ParticleSet set = box_set(2, 0, 100, 1.0);
  set.lattice = "hexagonal";
  const auto points = lattice_positions(set, 2, wide_lower, wide_upper);
  const double row_spacing = std::sqrt(3.0) / 2;
  const long long rows = static_cast<long long>(std::ceil(100 / row_spacing - 0.5));
  EXPECT_EQ(points.size(), static_cast<std::size_t>(rows * 100));
  EXPECT_EQ(points.size(), lattice_point_count(set, 2, wide_lower, wide_upper));
  // An interior point: its six nearest neighbours at distance dx, none closer.
  const std::size_t centre = static_cast<std::size_t>(rows / 2) * 100 + 50;
  int at_spacing = 0;
  double nearest = 1e9;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k == centre) continue;
    const double r = std::hypot(points[k][0] - points[centre][0], points[k][1] - points[centre][1]);
    nearest = std::min(nearest, r);
    if (std::abs(r - 1.0) < 1e-9) ++at_spacing;
  }
  EXPECT_EQ(at_spacing, 6);
  EXPECT_NEAR(nearest, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(lattice_cell_measure(set, 2), row_spacing);
}

TEST(LatticePolygon, CountEqualsBruteForceEvenOddRule) {
  ParticleSet set;
  set.spacing = 0.37;
  set.shape.kind = Shape::Kind::Polygon;
  // An L-shaped (non-convex) polygon, clockwise.
  set.shape.vertices = {{0, 0}, {0, 10.1}, {4.2, 10.1}, {4.2, 4.3}, {9.9, 4.3}, {9.9, 0}};
  const auto points = lattice_positions(set, 2, wide_lower, wide_upper);
  std::size_t expected = 0;
  for (long long j = 0; j < 40; ++j)
    for (long long i = 0; i < 40; ++i) {
      const double x = (i + 0.5) * 0.37, y = (j + 0.5) * 0.37;
      const bool inside = (x < 4.2 && y < 10.1) || (x < 9.9 && y < 4.3);
      if (inside) ++expected;
    }
  EXPECT_EQ(points.size(), expected);
  const double area = 4.2 * 10.1 + 5.7 * 4.3;
  EXPECT_LE(std::abs(static_cast<double>(points.size()) - area / (0.37 * 0.37)),
            2 * (10.1 + 9.9) / 0.37);
}

/// Winding number of a closed ring around `point` (Sunday's crossing form, counting signed
/// upward and downward crossings): nonzero inside. An independent rule from the fill's even-odd.
int winding_number(const std::vector<std::array<double, 2>>& ring, double x, double y) {
  int winding = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const auto& a = ring[k];
    const auto& b = ring[(k + 1) % ring.size()];
    const double side = (b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1]);
    if (a[1] <= y && b[1] > y && side > 0) ++winding;
    if (a[1] > y && b[1] <= y && side < 0) --winding;
  }
  return winding;
}

TEST(LatticePolygon, WithHolesFillsTheWaterOnlyCountedAgainstWindingNumbers) {
  ParticleSet set;
  set.spacing = 0.37;
  set.shape.kind = Shape::Kind::Polygon;
  // A concave shoreline (counter-clockwise) with a square island and a triangular one
  // (clockwise and counter-clockwise: orientation must not matter).
  set.shape.vertices = {{0, 0}, {9.9, 0}, {9.9, 4.3}, {4.2, 4.3}, {4.2, 10.1}, {0, 10.1}};
  set.shape.holes = {{{1, 1}, {1, 3.05}, {3.11, 3.05}, {3.11, 1}}, {{1, 6}, {3.3, 7.1}, {1.2, 9}}};
  const auto in_water = [&](double x, double y) {
    bool water = winding_number(set.shape.vertices, x, y) != 0;
    for (const auto& hole : set.shape.holes) water = water && winding_number(hole, x, y) == 0;
    return water;
  };
  const auto points = lattice_positions(set, 2, wide_lower, wide_upper);
  std::size_t expected = 0;
  for (long long j = 0; j < 40; ++j)
    for (long long i = 0; i < 40; ++i) {
      const double x = (i + 0.5) * 0.37, y = (j + 0.5) * 0.37;
      if (in_water(x, y)) ++expected;
    }
  EXPECT_EQ(points.size(), expected);
  EXPECT_EQ(lattice_point_count(set, 2, wide_lower, wide_upper), expected);
  for (const LatticePoint& point : points) {
    EXPECT_TRUE(in_water(point[0], point[1])) << point[0] << ", " << point[1];
  }
  // Jittered points stay in the water too.
  set.jitter = 0.45;
  for (const LatticePoint& point : lattice_positions(set, 2, wide_lower, wide_upper)) {
    EXPECT_TRUE(in_water(point[0], point[1])) << point[0] << ", " << point[1];
  }
}

double distance_to_segment(const std::array<double, 2>& a, const std::array<double, 2>& b,
                           double x, double y) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double t = std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  return std::hypot(x - a[0] - t * ex, y - a[1] - t * ey);
}

double distance_to_rings(const Shape& shape, double x, double y) {
  double nearest = INFINITY;
  std::vector<std::vector<std::array<double, 2>>> rings{{}};
  for (const auto& vertex : shape.vertices) rings[0].push_back({vertex[0], vertex[1]});
  for (const auto& hole : shape.holes) {
    rings.emplace_back();
    for (const auto& vertex : hole) rings.back().push_back({vertex[0], vertex[1]});
  }
  for (const auto& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k)
      nearest = std::min(nearest, distance_to_segment(ring[k], ring[(k + 1) % ring.size()], x, y));
  return nearest;
}

TEST(LatticePolygon, ClearanceLeavesOutExactlyThePointsNearAnEdgeCountedByBruteForce) {
  ParticleSet set;
  set.spacing = 0.37;
  set.shape.kind = Shape::Kind::Polygon;
  set.shape.vertices = {{0, 0}, {9.9, 0.2}, {9.9, 4.3}, {4.2, 4.3}, {4.2, 10.1}, {0, 10.1}};
  set.shape.holes = {{{1, 1}, {1, 3.05}, {3.11, 3.05}, {3.11, 1}}};
  const auto all = lattice_positions(set, 2, wide_lower, wide_upper);
  set.clearance = 0.3 * set.spacing;
  const auto kept = lattice_positions(set, 2, wide_lower, wide_upper);
  std::size_t expected = 0;
  for (const LatticePoint& point : all)
    if (distance_to_rings(set.shape, point[0], point[1]) >= set.clearance) ++expected;
  EXPECT_LT(expected, all.size());  // the shape's edges cut the lattice near some points
  EXPECT_EQ(kept.size(), expected);
  EXPECT_EQ(lattice_point_count(set, 2, wide_lower, wide_upper), expected);
  for (const LatticePoint& point : kept)
    EXPECT_GE(distance_to_rings(set.shape, point[0], point[1]), set.clearance)
        << point[0] << ", " << point[1];
}

TEST(LatticeRegion, YieldsEveryCandidateOfTheDomainBox) {
  ParticleSet set;
  set.spacing = 0.5;
  set.shape.kind = Shape::Kind::Region;
  const std::array<double, 3> lower{-2, -1, 0}, upper{2, 1, 0};
  const auto points = lattice_positions(set, 2, lower, upper);
  EXPECT_EQ(points.size(), 8u * 4u);
  EXPECT_DOUBLE_EQ(points.front()[0], -1.75);
  EXPECT_DOUBLE_EQ(points.front()[1], -0.75);
}

TEST(LatticeJitter, IsBoundedReproducibleAndSeeded) {
  ParticleSet set = box_set(2, 0, 10, 0.5);
  const auto regular = lattice_positions(set, 2, wide_lower, wide_upper);
  set.jitter = 0.2;
  set.jitter_seed = 42;
  const auto jittered = lattice_positions(set, 2, wide_lower, wide_upper);
  const auto again = lattice_positions(set, 2, wide_lower, wide_upper);
  set.jitter_seed = 43;
  const auto other_seed = lattice_positions(set, 2, wide_lower, wide_upper);
  ASSERT_EQ(jittered.size(), regular.size());
  EXPECT_EQ(jittered, again);
  EXPECT_NE(jittered, other_seed);
  double largest = 0, sum = 0;
  for (std::size_t k = 0; k < regular.size(); ++k)
    for (int d = 0; d < 2; ++d) {
      const double shift = jittered[k][d] - regular[k][d];
      largest = std::max(largest, std::abs(shift));
      sum += shift;
    }
  EXPECT_LE(largest, 0.2 * 0.5);
  EXPECT_GT(largest, 0.9 * 0.2 * 0.5);  // 800 uniform draws reach near the bound
  EXPECT_LT(std::abs(sum / (2.0 * regular.size())), 0.01);  // zero mean (the bound is about 5 sigma)
  for (const auto& p : jittered) EXPECT_EQ(p[2], 0.0);
}

TEST(LatticeCount, IsFastAndSaturatesForHugeCountsWithoutAllocating) {
  const ParticleSet box = box_set(2, 0, 1e6, 1e-3);
  EXPECT_DOUBLE_EQ(static_cast<double>(lattice_point_count(box, 2, wide_lower, {1e7, 1e7, 1e7})), 1e18);
  const ParticleSet ellipse = ellipse_set(2, {0, 0, 0}, {1e6, 1e6, 0}, 1e-3);
  const double expected = std::numbers::pi * 1e12 / 1e-6;
  EXPECT_NEAR(static_cast<double>(lattice_point_count(ellipse, 2, wide_lower, wide_upper)), expected, 1e-6 * expected);
  const ParticleSet cube = box_set(3, 0, 1e9, 1e-9);
  EXPECT_EQ(lattice_point_count(cube, 3, wide_lower, wide_upper), std::numeric_limits<std::size_t>::max());
}

TEST(LatticeCount, ModelEstimateSumsSetsAndMemoryCheckUsesIt) {
  Model model;
  model.dimension = 2;
  model.domain_lower = {0, 0, 0};
  model.domain_upper = {10, 10, 0};
  model.particle_sets.push_back(box_set(2, 0, 10, 1));    // 100
  model.particle_sets.push_back(box_set(2, 0, 10, 0.5));  // 400
  EXPECT_EQ(estimate_particle_count(model), 500u);
  const std::size_t bytes = estimate_bytes_per_particle(model);
  EXPECT_GT(bytes, 0u);
  DiagnosticSink fits, does_not_fit;
  EXPECT_TRUE(check_particle_memory(model, 500 * bytes, fits));
  EXPECT_FALSE(fits.has_errors());
  EXPECT_FALSE(check_particle_memory(model, 500 * bytes - 1, does_not_fit));
  EXPECT_TRUE(does_not_fit.has_errors());
}

}  // namespace
}  // namespace seiche
