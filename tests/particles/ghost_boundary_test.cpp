// Ghost particles on their own: positions of mirror and periodic images, copied scalars, mapped
// vectors, the ellipse's tangent mirror, confinement, wall distance, and the point of it all: with
// ghosts a kernel sum next to a flat wall equals the interior value.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "seiche/particles/boundary.hpp"
#include "seiche/particles/kernel.hpp"
#include "seiche/particles/neighbour_search.hpp"
#include "wall_builders.hpp"

namespace seiche {
namespace {

struct TwoDimensionalStore {
  ParticleStore store{2};
  FieldId radius, depth, velocity;
  TwoDimensionalStore(const std::vector<std::array<double, 2>>& points, double support) {
    store.add_set("fluid");
    std::vector<double> positions;
    for (const auto& p : points) positions.insert(positions.end(), {p[0], p[1]});
    store.append_particles(0, points.size(), positions.data());
    radius = store.add_field("R", FieldType::Scalar);
    depth = store.add_field("b", FieldType::Scalar);
    velocity = store.add_field("v", FieldType::Vector);
    for (std::size_t k = 0; k < points.size(); ++k) {
      store.component(radius, 0)[k] = support;
      store.component(depth, 0)[k] = 1.0 + k;
      store.component(velocity, 0)[k] = 1.0 + 10.0 * k;
      store.component(velocity, 1)[k] = 2.0 + 10.0 * k;
    }
  }
  std::array<double, 2> position(std::size_t k) const {
    return {store.component(store.position(), 0)[k], store.component(store.position(), 1)[k]};
  }
  std::array<double, 2> vector(std::size_t k) const {
    return {store.component(velocity, 0)[k], store.component(velocity, 1)[k]};
  }
};

const double unit_lower[3] = {0, 0, 0}, unit_upper[3] = {1, 1, 1};

TEST(GhostBoundary, BoxWallMirrorsAParticleNearOneFace) {
  TwoDimensionalStore s({{0.1, 0.5}, {0.5, 0.5}}, 0.25);
  GhostBoundary ghosts({box_wall({0, 0, 0}, {1, 1, 0})}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(s.store.ghost_count(), 1u);
  const std::size_t g = s.store.real_count();
  EXPECT_EQ(ghosts.source(0), 0u);
  EXPECT_EQ(s.store.ids()[g], s.store.ids()[0]);
  EXPECT_EQ(s.position(g), (std::array<double, 2>{-0.1, 0.5}));
  EXPECT_EQ(s.store.component(s.depth, 0)[g], 1.0);            // scalar copied
  EXPECT_EQ(s.store.component(s.radius, 0)[g], 0.25);          // radius copied
  EXPECT_EQ(s.vector(g), (std::array<double, 2>{-1.0, 2.0}));  // normal component reversed
}

TEST(GhostBoundary, BoxCornerGetsBothMirrorsAndTheDoubleImage) {
  TwoDimensionalStore s({{0.9, 0.8}}, 0.25);
  GhostBoundary ghosts({box_wall({0, 0, 0}, {1, 1, 0})}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(s.store.ghost_count(), 3u);
  std::vector<std::array<double, 4>> found;  // position and vector of each ghost
  for (std::size_t g = 1; g < 4; ++g)
    found.push_back({s.position(g)[0], s.position(g)[1], s.vector(g)[0], s.vector(g)[1]});
  std::sort(found.begin(), found.end());
  const double x = 2.0 - 0.9, y = 2.0 - 0.8;
  std::vector<std::array<double, 4>> expected = {
      {0.9, y, 1.0, -2.0}, {x, 0.8, -1.0, 2.0}, {x, y, -1.0, -2.0}};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(found, expected);
}

TEST(GhostBoundary, PeriodicAxisCopiesTranslatedWithVectorsUnchanged) {
  TwoDimensionalStore s({{0.05, 0.5}, {0.97, 0.5}, {0.5, 0.5}}, 0.1);
  GhostBoundary ghosts({axis_boundary(Boundary::Kind::Periodic, 0)}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(s.store.ghost_count(), 2u);
  EXPECT_EQ(s.position(3), (std::array<double, 2>{0.05 + 1.0, 0.5}));
  EXPECT_EQ(s.position(4), (std::array<double, 2>{0.97 - 1.0, 0.5}));
  EXPECT_EQ(s.vector(3), s.vector(0));
  EXPECT_EQ(s.vector(4), s.vector(1));
  EXPECT_EQ(s.store.component(s.depth, 0)[4], 2.0);
}

TEST(GhostBoundary, RefreshCopiesOnlyTheFieldsAskedFor) {
  TwoDimensionalStore s({{0.1, 0.5}}, 0.25);
  GhostBoundary ghosts({box_wall({0, 0, 0}, {1, 1, 0})}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  s.store.component(s.depth, 0)[0] = 42.0;
  s.store.component(s.velocity, 0)[0] = 5.0;
  ghosts.refresh(s.store, {s.depth});
  EXPECT_EQ(s.store.component(s.depth, 0)[1], 42.0);
  EXPECT_EQ(s.store.component(s.velocity, 0)[1], -1.0);  // not refreshed yet
  ghosts.refresh(s.store, {s.velocity});
  EXPECT_EQ(s.store.component(s.velocity, 0)[1], -5.0);
}

/// Independent check of a tangent mirror: the midpoint of particle and ghost lies on the ellipse
/// and the ghost - particle segment is along the ellipse's normal there.
void expect_tangent_mirror(const std::array<double, 2>& p, const std::array<double, 2>& g,
                           double cx, double cy, double a, double b) {
  const double mx = 0.5 * (p[0] + g[0]) - cx, my = 0.5 * (p[1] + g[1]) - cy;
  EXPECT_NEAR(mx * mx / (a * a) + my * my / (b * b), 1.0, 1e-12);
  const double nx = mx / (a * a), ny = my / (b * b);  // normal direction at the midpoint
  const double dx = g[0] - p[0], dy = g[1] - p[1];
  EXPECT_NEAR(nx * dy - ny * dx, 0.0, 1e-12 * std::hypot(nx, ny) * std::hypot(dx, dy));
  EXPECT_GT(nx * dx + ny * dy, 0.0);  // the ghost lies outside
}

TEST(GhostBoundary, EllipseWallMirrorsAcrossTheTangentAtTheClosestPoint) {
  const double cx = 10.0, cy = -5.0, a = 7.0, b = 12.5;
  // Near the wall in every quadrant, near both axis tips, one far inside.
  std::vector<std::array<double, 2>> points = {{cx + 6.5, cy + 1.0},
                                               {cx - 3.0, cy + 11.0},
                                               {cx - 4.9, cy - 8.6},
                                               {cx + 2.0, cy - 11.9},
                                               {cx + 6.8, cy},
                                               {cx, cy - 12.2},
                                               {cx, cy}};
  TwoDimensionalStore s(points, 1.0);
  GhostBoundary ghosts({ellipse_wall(cx, cy, a, b)}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(s.store.ghost_count(), points.size() - 1);
  for (std::size_t k = 0; k < s.store.ghost_count(); ++k) {
    const std::size_t g = s.store.real_count() + k, source = ghosts.source(k);
    expect_tangent_mirror(s.position(source), s.position(g), cx, cy, a, b);
    // Vector reflected by v - 2 (v.n) n: same length, v_g - v along the normal.
    const auto v = s.vector(source), w = s.vector(g);
    EXPECT_NEAR(std::hypot(w[0], w[1]), std::hypot(v[0], v[1]), 1e-12 * std::hypot(v[0], v[1]));
    const double dx = s.position(g)[0] - s.position(source)[0];
    const double dy = s.position(g)[1] - s.position(source)[1];
    EXPECT_NEAR((w[0] - v[0]) * dy - (w[1] - v[1]) * dx, 0.0, 1e-9 * std::hypot(v[0], v[1]));
    EXPECT_EQ(s.store.component(s.depth, 0)[g], s.store.component(s.depth, 0)[source]);
  }
}

/// Distance from a point to the ellipse (centre 0) by sampling the parameter angle and refining
/// the best sample by golden-section search: independent of the library's Newton iteration.
double sampled_ellipse_distance(double x, double y, double a, double b) {
  const auto distance = [&](double t) {
    return std::hypot(x - a * std::cos(t), y - b * std::sin(t));
  };
  const int samples = 720;
  int best = 0;
  for (int k = 1; k < samples; ++k)
    if (distance(2 * M_PI * k / samples) < distance(2 * M_PI * best / samples)) best = k;
  double low = 2 * M_PI * (best - 1) / samples, high = 2 * M_PI * (best + 1) / samples;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double left = high - golden * (high - low), right = low + golden * (high - low);
    if (distance(left) < distance(right))
      high = right;
    else
      low = left;
  }
  return distance(0.5 * (low + high));
}

TEST(GhostBoundary, EllipseGhostsExistExactlyForParticlesWithinRmaxOfTheWall) {
  const double a = 700.0, b = 1250.0, support = 60.0;
  std::mt19937 random(29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::array<double, 2>> points;
  while (points.size() < 3000) {
    const double u = unit(random), v = unit(random);
    if (u * u + v * v < 1.0) points.push_back({a * u, b * v});
  }
  TwoDimensionalStore s(points, support);
  GhostBoundary wall({ellipse_wall(0, 0, a, b)}, 2, unit_lower, unit_upper);
  wall.rebuild(s.store, s.radius);
  std::vector<bool> has_ghost(points.size(), false);
  for (std::size_t g = 0; g < wall.ghost_count(); ++g) has_ghost[wall.source(g)] = true;
  int near_wall = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double distance = sampled_ellipse_distance(points[k][0], points[k][1], a, b);
    if (std::abs(distance - support) < 1e-6) continue;  // too close to call
    EXPECT_EQ(has_ghost[k], distance < support) << k << " at distance " << distance;
    near_wall += distance < support ? 1 : 0;
    if (has_ghost[k]) {
      const double* p = points[k].data();
      EXPECT_NEAR(-wall.wall_distance(p), distance, 1e-9 * a);
    }
  }
  EXPECT_GT(near_wall, 100);
}

TEST(GhostBoundary, ConfineReflectsEscapedParticlesAndWrapsPeriodicOnes) {
  TwoDimensionalStore s({{-0.05, 0.5}, {0.5, 1.02}, {0.5, 0.5}}, 0.1);
  s.store.component(s.velocity, 0)[0] = -1.0;
  s.store.component(s.velocity, 1)[0] = 0.3;
  GhostBoundary walls({box_wall({0, 0, 0}, {1, 1, 0})}, 2, unit_lower, unit_upper);
  EXPECT_EQ(walls.confine(s.store, s.velocity), 2u);
  EXPECT_EQ(s.position(0), (std::array<double, 2>{0.05, 0.5}));
  EXPECT_EQ(s.vector(0), (std::array<double, 2>{1.0, 0.3}));
  EXPECT_NEAR(s.position(1)[1], 0.98, 1e-15);
  EXPECT_EQ(s.vector(1)[1], -12.0);
  EXPECT_EQ(s.position(2), (std::array<double, 2>{0.5, 0.5}));

  TwoDimensionalStore p({{1.02, 0.5}, {-0.01, 0.5}}, 0.1);
  GhostBoundary periodic({axis_boundary(Boundary::Kind::Periodic, 0)}, 2, unit_lower, unit_upper);
  EXPECT_EQ(periodic.confine(p.store, p.velocity), 2u);
  EXPECT_NEAR(p.position(0)[0], 0.02, 1e-15);
  EXPECT_NEAR(p.position(1)[0], 0.99, 1e-15);
  EXPECT_EQ(p.vector(0), (std::array<double, 2>{1.0, 2.0}));
}

TEST(GhostBoundary, ConfineBringsAParticleBackInsideAnEllipseAndReversesItsNormalSpeed) {
  const double a = 700.0, b = 1250.0;
  TwoDimensionalStore s({{0.0, 1251.0}}, 10.0);
  s.store.component(s.velocity, 0)[0] = 0.5;
  s.store.component(s.velocity, 1)[0] = 2.0;
  GhostBoundary wall({ellipse_wall(0, 0, a, b)}, 2, unit_lower, unit_upper);
  EXPECT_EQ(wall.confine(s.store, s.velocity), 1u);
  EXPECT_NEAR(s.position(0)[1], 1249.0, 1e-9);
  EXPECT_NEAR(s.position(0)[0], 0.0, 1e-9);
  EXPECT_NEAR(s.vector(0)[0], 0.5, 1e-12);
  EXPECT_NEAR(s.vector(0)[1], -2.0, 1e-12);
  const double point[2] = {s.position(0)[0], s.position(0)[1]};
  EXPECT_LT(wall.wall_distance(point), 1.0);
}

TEST(GhostBoundary, WallDistanceIsSignedAndTheLargestOverWalls) {
  GhostBoundary box({box_wall({0, 0, 0}, {2, 1, 0})}, 2, unit_lower, unit_upper);
  const double inside[2] = {0.3, 0.6}, outside[2] = {2.5, 0.5};
  EXPECT_DOUBLE_EQ(box.wall_distance(inside), -0.3);
  EXPECT_DOUBLE_EQ(box.wall_distance(outside), 0.5);
  GhostBoundary ellipse({ellipse_wall(0, 0, 3, 2)}, 2, unit_lower, unit_upper);
  const double centre[2] = {0, 0}, beyond_tip[2] = {4, 0};
  EXPECT_NEAR(ellipse.wall_distance(centre), -2.0, 1e-12);
  EXPECT_NEAR(ellipse.wall_distance(beyond_tip), 1.0, 1e-12);
  GhostBoundary none({}, 2, unit_lower, unit_upper);
  EXPECT_TRUE(none.empty());
  EXPECT_LT(none.wall_distance(centre), 0.0);
}

TEST(GhostBoundary, CheckBoundariesReportsWhatItCannotDo) {
  Boundary polygon = box_wall({0, 0, 0}, {1, 1, 0});
  polygon.shape.kind = Shape::Kind::Polygon;
  polygon.where = {"case.xml", 12, 0};
  std::vector<Boundary> boundaries = {polygon, ellipse_wall(0, 0, 1, 1),
                                      axis_boundary(Boundary::Kind::Periodic, 2)};
  DiagnosticSink sink;
  check_boundaries(boundaries, 3, unit_lower, unit_upper, sink);
  EXPECT_EQ(sink.error_count(), 2);  // the polygon and the 3D ellipse; axis 2 is fine in 3D
  EXPECT_EQ(sink.all()[0].where.line, 12);
  DiagnosticSink two_d;
  check_boundaries(boundaries, 2, unit_lower, unit_upper, two_d);
  EXPECT_EQ(two_d.error_count(), 2);  // the polygon and axis 2 in 2D
}

/// Density-like sum S_i = sum_j V_j W(r_ij, R_i) over the neighbour list.
std::vector<double> kernel_sums(const ParticleStore& store, FieldId radius, double volume,
                                const NeighbourList& list) {
  std::vector<double> sums(list.particle_count(), 0.0);
  const double* x = store.component(store.position(), 0);
  const double* y = store.component(store.position(), 1);
  const double* r = store.component(radius, 0);
  for (std::size_t i = 0; i < list.particle_count(); ++i)
    for (std::uint64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.neighbours[k];
      sums[i] += volume *
                 kernel_value(KernelId::WendlandC2, 2, std::hypot(x[i] - x[j], y[i] - y[j]), r[i]);
    }
  return sums;
}

/// The same sum on the infinite lattice, computed from the lattice offsets alone.
double infinite_lattice_sum(double dx, double support) {
  double sum = 0.0;
  const int reach = static_cast<int>(support / dx) + 1;
  for (int m = -reach; m <= reach; ++m)
    for (int n = -reach; n <= reach; ++n)
      sum += dx * dx * kernel_value(KernelId::WendlandC2, 2, dx * std::hypot(m, n), support);
  return sum;
}

TEST(GhostBoundary, KernelSumNextToAFlatWallRecoversTheInteriorValue) {
  // A square lattice at (k + 1/2) dx in [0, 1]^2, walls on the box: the mirror images continue
  // the lattice, so the sum next to a wall and in a corner equals the infinite-lattice sum (its
  // lattice bias included) to rounding, while without ghosts it falls short.
  const int cells = 40;
  const double dx = 1.0 / cells, support = 2.6 * dx;
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) points.push_back({(i + 0.5) * dx, (j + 0.5) * dx});
  TwoDimensionalStore s(points, support);
  const std::size_t middle = (cells / 2) * cells + cells / 2, at_wall = cells / 2, corner = 0;
  NeighbourSearch search(2);
  search.build(s.store, s.radius);
  const auto bare = kernel_sums(s.store, s.radius, dx * dx, search.list());
  GhostBoundary walls({box_wall({0, 0, 0}, {1, 1, 0})}, 2, unit_lower, unit_upper);
  walls.rebuild(s.store, s.radius);
  search.build(s.store, s.radius);
  const auto mirrored = kernel_sums(s.store, s.radius, dx * dx, search.list());
  const double lattice = infinite_lattice_sum(dx, support);
  EXPECT_NEAR(mirrored[middle], lattice, 1e-12);
  EXPECT_NEAR(mirrored[at_wall], lattice, 1e-12);
  EXPECT_NEAR(mirrored[corner], lattice, 1e-12);
  EXPECT_NEAR(bare[middle], lattice, 1e-12);
  EXPECT_LT(bare[at_wall], 0.9 * lattice);  // the truncation deficit the ghosts remove
  EXPECT_LT(bare[corner], 0.7 * lattice);
}

}  // namespace
}  // namespace seiche
