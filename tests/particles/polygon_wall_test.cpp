// Polygon walls (docs/particles.md, "Polygon walls"): the ghosts and the pair list around every
// kind of corner, a narrow bay, a peninsula thinner than a kernel radius and an island near the
// shore, against a brute-force application of the documented rules written here (closest points
// over every edge, a parametric segment test); confinement; a 200-gon against the ellipse wall
// of the same circle.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "seiche/particles/boundary.hpp"
#include "seiche/particles/neighbour_search.hpp"
#include "wall_builders.hpp"

namespace seiche {
namespace {

using Point = std::array<double, 2>;
using Ring = std::vector<Point>;

constexpr double kLower[3] = {-10, -10, 0}, kUpper[3] = {90, 90, 0};

// --- the brute force -------------------------------------------------------------------------

double cross(const Point& u, const Point& v) { return u[0] * v[1] - u[1] * v[0]; }
Point minus(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1]}; }

/// Closed segments [a, b] and [c, d] share a point: solved parametrically,
/// a + t (b - a) = c + u (d - c) with t, u in [0, 1]; parallel segments meet when collinear and
/// overlapping.
bool segments_share_a_point(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Point r = minus(b, a), s = minus(d, c), q = minus(c, a);
  const double denominator = cross(r, s);
  if (denominator == 0) {
    if (cross(q, r) != 0) return false;
    const double rr = r[0] * r[0] + r[1] * r[1];
    const double t0 = (q[0] * r[0] + q[1] * r[1]) / rr;
    const double t1 = t0 + (s[0] * r[0] + s[1] * r[1]) / rr;
    return std::max(t0, t1) >= 0 && std::min(t0, t1) <= 1;
  }
  const double t = cross(q, s) / denominator, u = cross(q, r) / denominator;
  return t >= 0 && t <= 1 && u >= 0 && u <= 1;
}

struct BruteForceWall {
  std::vector<Ring> rings;  // the outer ring, then the holes
  struct Edge {
    Point a, b;
  };
  std::vector<Edge> edges;

  explicit BruteForceWall(const Boundary& wall) {
    rings.push_back(wall.shape.vertices);
    for (const Ring& hole : wall.shape.holes) rings.push_back(hole);
    for (const Ring& ring : rings)
      for (std::size_t k = 0; k < ring.size(); ++k) edges.push_back({ring[k], ring[(k + 1) % ring.size()]});
  }

  /// The closest point of ring r to x over all its edges (foot of the perpendicular, clamped).
  Point closest(std::size_t r, const Point& x) const {
    const Ring& ring = rings[r];
    Point best{0, 0};
    double best_distance = INFINITY;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Point a = ring[k], b = ring[(k + 1) % ring.size()];
      const Point d = minus(b, a);
      const double t = std::clamp(((x[0] - a[0]) * d[0] + (x[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]), 0.0, 1.0);
      const Point p{a[0] + t * d[0], a[1] + t * d[1]};
      const double distance = std::hypot(x[0] - p[0], x[1] - p[1]);
      if (distance < best_distance) {
        best_distance = distance;
        best = p;
      }
    }
    return best;
  }

  /// The segment from x to y meets an edge.
  bool hidden(const Point& x, const Point& y) const {
    for (const Edge& edge : edges)
      if (segments_share_a_point(x, y, edge.a, edge.b)) return true;
    return false;
  }
};

// --- the scene ------------------------------------------------------------------------------

/// Particles on a jittered lattice of spacing 1 in the water of `wall` (kept when the fill's own
/// even-odd test says water), radii 2.6 +- 10 %, a random velocity.
struct Scene {
  Boundary wall;
  ParticleStore store{2};
  FieldId radius, velocity;

  Scene(const Boundary& wall_, unsigned seed) : wall(wall_) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-0.25, 0.25), unit(0, 1);
    std::vector<double> positions;
    for (double y = kLower[1] + 0.5; y < kUpper[1]; y += 1.0)
      for (double x = kLower[0] + 0.5; x < kUpper[0]; x += 1.0) {
        const Point p{x + jitter(random), y + jitter(random)};
        if (in_water(p)) positions.insert(positions.end(), p.begin(), p.end());
      }
    store.add_set("water");
    store.append_particles(0, positions.size() / 2, positions.data());
    radius = store.add_field("R", FieldType::Scalar);
    velocity = store.add_field("v", FieldType::Vector);
    for (std::size_t k = 0; k < store.real_count(); ++k) {
      store.component(radius, 0)[k] = 2.6 * (0.9 + 0.2 * unit(random));
      for (int a = 0; a < 2; ++a) store.component(velocity, a)[k] = unit(random) - 0.5;
    }
  }

  /// Crossing parity over every ring (independent of the library's cell test).
  bool in_water(const Point& p) const {
    BruteForceWall brute(wall);
    bool inside = false;
    for (const Ring& ring : brute.rings)
      for (std::size_t a = 0, b = ring.size() - 1; a < ring.size(); b = a++)
        if ((ring[a][1] > p[1]) != (ring[b][1] > p[1]) &&
            p[0] < (ring[b][0] - ring[a][0]) * (p[1] - ring[a][1]) / (ring[b][1] - ring[a][1]) + ring[a][0])
          inside = !inside;
    return inside;
  }

  Point position(std::size_t k) const {
    return {store.component(store.position(), 0)[k], store.component(store.position(), 1)[k]};
  }
  double largest_radius() const {
    return *std::max_element(store.component(radius, 0), store.component(radius, 0) + store.real_count());
  }
};

/// A pair of the list: (i, source, ring), ring -1 for a real neighbour j = source.
using Pair = std::tuple<std::size_t, std::size_t, int>;

struct Image {
  std::size_t source;
  int ring;
  Point wall_point, position;
};

/// The documented image rule, brute force: a real particle within Rmax of ring r gets 2p - x.
std::vector<Image> expected_images(const Scene& scene) {
  const BruteForceWall brute(scene.wall);
  const double reach = scene.largest_radius();
  std::vector<Image> images;
  for (std::size_t r = 0; r < brute.rings.size(); ++r)
    for (std::size_t k = 0; k < scene.store.real_count(); ++k) {
      const Point x = scene.position(k);
      const Point p = brute.closest(r, x);
      if (std::hypot(x[0] - p[0], x[1] - p[1]) < reach)
        images.push_back({k, static_cast<int>(r), p, {2 * p[0] - x[0], 2 * p[1] - x[1]}});
    }
  return images;
}

/// The documented pair and visibility rules, brute force.
std::vector<Pair> expected_pairs(const Scene& scene, const std::vector<Image>& images, bool visibility = true) {
  const BruteForceWall brute(scene.wall);
  const double* R = scene.store.component(scene.radius, 0);
  const std::size_t real = scene.store.real_count();
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < real; ++i) {
    const Point xi = scene.position(i);
    for (std::size_t j = 0; j < real; ++j) {
      const Point xj = scene.position(j);
      const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], reach = std::max(R[i], R[j]);
      if (dx * dx + dy * dy < reach * reach && (!visibility || i == j || !brute.hidden(xi, xj)))
        pairs.emplace_back(i, j, -1);
    }
    for (const Image& image : images) {
      const double dx = xi[0] - image.position[0], dy = xi[1] - image.position[1];
      const double reach = std::max(R[i], R[image.source]);
      if (dx * dx + dy * dy < reach * reach &&
          (!visibility || (!scene.in_water(image.position) &&
                           (image.source == i || !brute.hidden(xi, scene.position(image.source))))))
        pairs.emplace_back(i, image.source, image.ring);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

/// The ring of each ghost: the expected image with its source and position (to 1e-9).
std::vector<int> ghost_rings(const Scene& scene, const GhostBoundary& ghosts, const std::vector<Image>& images) {
  std::vector<int> rings;
  const std::size_t real = scene.store.real_count();
  for (std::size_t g = 0; g < ghosts.ghost_count(); ++g) {
    const Point x = scene.position(real + g);
    int ring = -2;
    for (const Image& image : images)
      if (image.source == ghosts.source(g) &&
          std::hypot(x[0] - image.position[0], x[1] - image.position[1]) < 1e-9)
        ring = image.ring;
    EXPECT_NE(ring, -2) << "ghost " << g << " of particle " << ghosts.source(g) << " at (" << x[0]
                        << ", " << x[1] << ") is no image of the rule";
    rings.push_back(ring);
  }
  return rings;
}

std::vector<Pair> listed_pairs(const Scene& scene, const GhostBoundary& ghosts, const NeighbourList& list,
                               const std::vector<int>& rings) {
  const std::size_t real = scene.store.real_count();
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < real; ++i)
    for (std::uint64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::size_t j = list.neighbours[k];
      if (j < real) pairs.emplace_back(i, j, -1);
      else pairs.emplace_back(i, ghosts.source(j - real), rings[j - real]);
    }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

/// Ghosts, list and brute force for one scene; returns the number of pairs visibility hid.
std::size_t expect_rules_hold(Scene& scene, int threads = 2) {
  GhostBoundary ghosts({scene.wall}, 2, kLower, kUpper);
  ghosts.rebuild(scene.store, scene.radius);
  NeighbourSearch search(2);
  search.set_domain(kLower, kUpper);
  search.set_threads(threads);
  search.set_pair_filter(ghosts.pair_filter());
  EXPECT_NE(ghosts.pair_filter(), nullptr);
  search.build(scene.store, scene.radius);

  const std::vector<Image> images = expected_images(scene);
  EXPECT_EQ(ghosts.ghost_count(), images.size());
  const std::vector<int> rings = ghost_rings(scene, ghosts, images);
  // Vectors map by L = I - 2 n n^T, n = (x - p)/|x - p| of the rule.
  const std::size_t real = scene.store.real_count();
  for (std::size_t g = 0; g < ghosts.ghost_count(); ++g)
    for (const Image& image : images) {
      if (image.source != ghosts.source(g) || image.ring != rings[g]) continue;
      const Point x = scene.position(image.source);
      const double length = std::hypot(x[0] - image.wall_point[0], x[1] - image.wall_point[1]);
      if (length < 1e-6) continue;
      const Point n{(x[0] - image.wall_point[0]) / length, (x[1] - image.wall_point[1]) / length};
      const double* v[2] = {scene.store.component(scene.velocity, 0), scene.store.component(scene.velocity, 1)};
      const double vn = v[0][image.source] * n[0] + v[1][image.source] * n[1];
      for (int a = 0; a < 2; ++a) EXPECT_NEAR(v[a][real + g], v[a][image.source] - 2 * vn * n[a], 1e-9);
    }
  const std::vector<Pair> expected = expected_pairs(scene, images);
  EXPECT_EQ(listed_pairs(scene, ghosts, search.list(), rings), expected);
  return expected_pairs(scene, images, false).size() - expected.size();
}

TEST(PolygonWall, ConvexCornersImageAcrossTheNearerEdgeOnly) {
  // A triangle with 45-degree corners at (0, 0) and (60, 60) and a right angle at (60, 0).
  Scene scene(polygon_wall({{0, 0}, {60, 0}, {60, 60}}), 3);
  expect_rules_hold(scene);
  // Every particle near the acute corner has one image (a deficit wedge, no corner image).
  GhostBoundary ghosts({scene.wall}, 2, kLower, kUpper);
  ghosts.rebuild(scene.store, scene.radius);
  std::vector<int> images_of(scene.store.real_count(), 0);
  for (std::size_t g = 0; g < ghosts.ghost_count(); ++g) ++images_of[ghosts.source(g)];
  EXPECT_EQ(*std::max_element(images_of.begin(), images_of.end()), 1);
}

TEST(PolygonWall, ConcaveCornersMirrorThroughTheVertex) {
  // An L: the vertex (30, 30) is a concave corner of the water.
  Scene scene(polygon_wall({{0, 0}, {60, 0}, {60, 30}, {30, 30}, {30, 60}, {0, 60}}), 4);
  expect_rules_hold(scene);
  // Some images are point reflections through the vertex: x' = 2 (30, 30) - x.
  GhostBoundary ghosts({scene.wall}, 2, kLower, kUpper);
  ghosts.rebuild(scene.store, scene.radius);
  int through_vertex = 0;
  for (std::size_t g = 0; g < ghosts.ghost_count(); ++g) {
    const Point x = scene.position(ghosts.source(g)), image = scene.position(scene.store.real_count() + g);
    through_vertex += std::hypot(image[0] + x[0] - 60, image[1] + x[1] - 60) < 1e-9 ? 1 : 0;
  }
  EXPECT_GT(through_vertex, 3);
}

TEST(PolygonWall, NarrowBayNarrowerThanAKernelRadius) {
  // A bay 2 wide (less than R = 2.6) and 10 deep in the top shore.
  Scene scene(polygon_wall({{0, 0}, {60, 0}, {60, 30}, {31, 30}, {31, 40}, {29, 40}, {29, 30}, {0, 30}}), 5);
  EXPECT_GT(expect_rules_hold(scene), 0u);  // pairs round the bay's mouth are hidden
}

TEST(PolygonWall, ThinPeninsulaHidesThePairsAcrossIt) {
  // A spit of land 0.8 wide (a third of a kernel radius) and 20 long from the bottom shore.
  Scene scene(polygon_wall({{0, 0}, {29.1, 0}, {29.1, 20}, {29.9, 20}, {29.9, 0}, {60, 0}, {60, 40}, {0, 40}}), 6);
  const std::size_t hidden = expect_rules_hold(scene);
  // Both rows beside the spit (about 2 x 20 particles) see several particles across it.
  EXPECT_GT(hidden, 100u);
}

TEST(PolygonWall, IslandNearTheShoreGivesAnImagePerRing) {
  // A square island 1.5 off the bottom shore and a triangular one in open water, narrower than
  // twice a radius near its corners (images that come out in the water on its other side).
  const Boundary wall = polygon_wall({{0, 0}, {60, 0}, {60, 40}, {0, 40}},
                                     {{{10, 1.5}, {10, 8}, {20, 8}, {20, 1.5}}, {{35, 15}, {50, 20}, {40, 30}}});
  Scene scene(wall, 7);
  EXPECT_GT(expect_rules_hold(scene), 0u);
  // Between the island and the shore, particles have an image from each.
  GhostBoundary ghosts({scene.wall}, 2, kLower, kUpper);
  ghosts.rebuild(scene.store, scene.radius);
  std::vector<int> images_of(scene.store.real_count(), 0);
  for (std::size_t g = 0; g < ghosts.ghost_count(); ++g) ++images_of[ghosts.source(g)];
  int two = 0;
  for (std::size_t k = 0; k < images_of.size(); ++k) {
    const Point x = scene.position(k);
    if (x[0] > 11 && x[0] < 19 && x[1] < 1.5) two += images_of[k] == 2 ? 1 : 0;
  }
  EXPECT_GT(two, 5);
}

TEST(PolygonWall, ListIsTheSameForOneAndTwoThreads) {
  const Boundary wall = polygon_wall({{0, 0}, {29.1, 0}, {29.1, 20}, {29.9, 20}, {29.9, 0}, {60, 0}, {60, 40}, {0, 40}},
                                     {{{10, 25}, {10, 30}, {20, 30}}});
  Scene scene(wall, 8);
  GhostBoundary ghosts({scene.wall}, 2, kLower, kUpper);
  ghosts.rebuild(scene.store, scene.radius);
  NeighbourSearch one(2), two(2);
  for (NeighbourSearch* search : {&one, &two}) {
    search->set_domain(kLower, kUpper);
    search->set_pair_filter(ghosts.pair_filter());
  }
  one.set_threads(1);
  two.set_threads(2);
  one.build(scene.store, scene.radius);
  two.build(scene.store, scene.radius);
  EXPECT_EQ(one.list().offsets, two.list().offsets);
  EXPECT_EQ(one.list().neighbours, two.list().neighbours);
}

TEST(PolygonWall, ConfineReflectsAcrossTheCrossedEdgeAndCountsIt) {
  Scene scene(polygon_wall({{0, 0}, {60, 0}, {60, 40}, {0, 40}}, {{{10, 10}, {20, 10}, {20, 20}, {10, 20}}}), 9);
  const std::size_t real = scene.store.real_count();
  double* x[2] = {scene.store.component(scene.store.position(), 0), scene.store.component(scene.store.position(), 1)};
  double* v[2] = {scene.store.component(scene.velocity, 0), scene.store.component(scene.velocity, 1)};
  // Particle 0 0.3 below the bottom shore moving down; particle 1 0.2 inside the island's left
  // edge moving right.
  x[0][0] = 30; x[1][0] = -0.3; v[0][0] = 0.1; v[1][0] = -1;
  x[0][1] = 10.2; x[1][1] = 15; v[0][1] = 2; v[1][1] = 0.5;
  GhostBoundary ghosts({scene.wall}, 2, kLower, kUpper);
  std::size_t reflected = 0;
  EXPECT_EQ(ghosts.confine(scene.store, scene.velocity, &reflected), 2u);
  EXPECT_EQ(reflected, 2u);
  EXPECT_NEAR(x[1][0], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(v[0][0], 0.1);
  EXPECT_DOUBLE_EQ(v[1][0], 1);
  EXPECT_NEAR(x[0][1], 9.8, 1e-12);
  EXPECT_DOUBLE_EQ(v[0][1], -2);
  EXPECT_DOUBLE_EQ(v[1][1], 0.5);
  // Nothing else moved, and a second confine moves nothing.
  EXPECT_EQ(ghosts.confine(scene.store, scene.velocity, &reflected), 0u);
  EXPECT_EQ(reflected, 0u);
  EXPECT_GT(real, 100u);
}

TEST(PolygonWall, WallDistanceIsSignedDistanceToTheNearestRing) {
  const Boundary wall = polygon_wall({{0, 0}, {60, 0}, {60, 40}, {0, 40}}, {{{10, 10}, {20, 10}, {20, 20}, {10, 20}}});
  GhostBoundary ghosts({wall}, 2, kLower, kUpper);
  const double water[2] = {5, 15}, island[2] = {12, 15}, outside[2] = {-3, -4};
  EXPECT_NEAR(ghosts.wall_distance(water), -5, 1e-12);
  EXPECT_NEAR(ghosts.wall_distance(island), 2, 1e-12);
  EXPECT_NEAR(ghosts.wall_distance(outside), 5, 1e-12);
}

TEST(PolygonWall, A200GonsImagesAreWithinTheChordBoundOfTheCircles) {
  // A regular 200-gon inscribed in the circle of radius a = 30 about (40, 40), edge h.
  // Against the circle's image of a particle d from the wall, the polygon's is off by at most
  // 2 a (1 - cos(pi/N)) + 2 a (1 - cos t) radially (t <= pi/N the angle between the normals)
  // plus 2 d sin t tangentially: about h^2 / a + d h / a with h = 2 a sin(pi/N).
  const int n = 200;
  const double a = 30, pi = std::acos(-1.0);
  Ring ring;
  for (int k = 0; k < n; ++k) ring.push_back({40 + a * std::cos(2 * pi * k / n), 40 + a * std::sin(2 * pi * k / n)});
  const double h = 2 * a * std::sin(pi / n);
  Scene polygon(polygon_wall(ring), 10);
  Scene circle = polygon;
  GhostBoundary polygon_ghosts({polygon.wall}, 2, kLower, kUpper);
  GhostBoundary circle_ghosts({ellipse_wall(40, 40, a, a)}, 2, kLower, kUpper);
  polygon_ghosts.rebuild(polygon.store, polygon.radius);
  circle_ghosts.rebuild(circle.store, circle.radius);
  const double reach = polygon.largest_radius(), bound = (h * h + reach * h) / a;
  std::vector<int> circle_ghost_of(polygon.store.real_count(), -1);
  for (std::size_t g = 0; g < circle_ghosts.ghost_count(); ++g) circle_ghost_of[circle_ghosts.source(g)] = static_cast<int>(g);
  double worst = 0;
  std::size_t compared = 0;
  for (std::size_t g = 0; g < polygon_ghosts.ghost_count(); ++g) {
    const int c = circle_ghost_of[polygon_ghosts.source(g)];
    if (c < 0) continue;  // within reach of the polygon, not of the circle (the margin between)
    const Point p = polygon.position(polygon.store.real_count() + g);
    const Point q = circle.position(circle.store.real_count() + c);
    worst = std::max(worst, std::hypot(p[0] - q[0], p[1] - q[1]));
    ++compared;
  }
  EXPECT_GT(compared, 400u);
  EXPECT_LE(worst, bound) << "h = " << h << ", R = " << reach;
  EXPECT_GT(worst, 0.0);
}

}  // namespace
}  // namespace seiche
