// Ghosts of a tensor field: a mirror image carries L T L^T, L the image's linear map, the same L
// that maps vectors (read here from the ghosts of unit vector fields, and for the ellipse also
// from the geometry: L = I - 2 n n^T with n along ghost - source); a periodic copy carries T.
// Box walls in 2D and 3D (corner images included), an ellipse wall, a periodic axis.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "seiche/particles/boundary.hpp"
#include "wall_builders.hpp"

namespace seiche {
namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

/// Particles at `points`, radius R, a tensor field T of varied values and the unit vector fields
/// e0, e1, e2 (whose ghosts are the columns of each image's L).
struct TensorStore {
  int d;
  ParticleStore store;
  FieldId radius, tensor, unit[3] = {-1, -1, -1};
  TensorStore(int dimension, const std::vector<std::array<double, 3>>& points, double support)
      : d(dimension), store(dimension) {
    store.add_set("fluid");
    std::vector<double> positions;
    for (const auto& p : points) positions.insert(positions.end(), p.begin(), p.begin() + d);
    store.append_particles(0, points.size(), positions.data());
    radius = store.add_field("R", FieldType::Scalar);
    tensor = store.add_field("T", FieldType::Tensor);
    const char* const unit_names[3] = {"e0", "e1", "e2"};
    for (int a = 0; a < d; ++a) unit[a] = store.add_field(unit_names[a], FieldType::Vector);
    EXPECT_EQ(store.component_count(tensor), d * d);
    fill(1);
    for (std::size_t k = 0; k < points.size(); ++k) {
      store.component(radius, 0)[k] = support;
      for (int a = 0; a < d; ++a) store.component(unit[a], a)[k] = 1.0;
    }
  }
  void fill(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> value(-2.0, 2.0);
    for (std::size_t k = 0; k < store.real_count(); ++k)
      for (int c = 0; c < d * d; ++c) store.component(tensor, c)[k] = value(random);
  }
  Matrix tensor_at(std::size_t k) const {
    Matrix t{};
    for (int r = 0; r < d; ++r)
      for (int c = 0; c < d; ++c) t[r][c] = store.component(tensor, r * d + c)[k];
    return t;
  }
  /// The linear map of ghost k: column a is the ghost's value of e_a.
  Matrix linear_map(std::size_t k) const {
    Matrix l{};
    for (int a = 0; a < d; ++a)
      for (int r = 0; r < d; ++r) l[r][a] = store.component(unit[a], r)[k];
    return l;
  }
};

Matrix conjugate(const Matrix& l, const Matrix& t, int d) {  // L T L^T by its definition
  Matrix result{};
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c)
      for (int k = 0; k < d; ++k)
        for (int m = 0; m < d; ++m) result[r][c] += l[r][k] * t[k][m] * l[c][m];
  return result;
}

/// Every ghost's T is L T_source L^T, L from the unit fields; returns how many ghosts.
std::size_t expect_conjugated(const TensorStore& s, const GhostBoundary& ghosts, double tolerance) {
  const std::size_t real = s.store.real_count();
  for (std::size_t g = 0; g < s.store.ghost_count(); ++g) {
    const Matrix expected = conjugate(s.linear_map(real + g), s.tensor_at(ghosts.source(g)), s.d);
    const Matrix ghost = s.tensor_at(real + g);
    for (int r = 0; r < s.d; ++r)
      for (int c = 0; c < s.d; ++c)
        EXPECT_NEAR(ghost[r][c], expected[r][c], tolerance) << "ghost " << g << " [" << r << "][" << c << "]";
  }
  return s.store.ghost_count();
}

const double unit_lower[3] = {0, 0, 0}, unit_upper[3] = {1, 1, 1};

TEST(GhostTensor, BoxWallFlipsTheRowAndColumnOfTheMirroredAxisExactly) {
  // Near the face x = 0 and in the corner (x, y) near (1, 1): images across x, y and both.
  TensorStore s(2, {{0.1, 0.5, 0}, {0.9, 0.85, 0}, {0.5, 0.5, 0}}, 0.25);
  GhostBoundary ghosts({box_wall({0, 0, 0}, {1, 1, 0})}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(expect_conjugated(s, ghosts, 0.0), 4u);
  const std::size_t g = s.store.real_count();  // the image of particle 0 across x = 0
  ASSERT_EQ(ghosts.source(0), 0u);
  const Matrix source = s.tensor_at(0), ghost = s.tensor_at(g);
  EXPECT_EQ(ghost[0][0], source[0][0]);
  EXPECT_EQ(ghost[0][1], -source[0][1]);
  EXPECT_EQ(ghost[1][0], -source[1][0]);
  EXPECT_EQ(ghost[1][1], source[1][1]);
}

TEST(GhostTensor, BoxWallIn3DMapsCornerImagesAndRefreshFollowsNewValues) {
  TensorStore s(3, {{0.1, 0.9, 0.5}, {0.05, 0.1, 0.08}, {0.5, 0.5, 0.5}}, 0.2);
  GhostBoundary ghosts({box_wall({0, 0, 0}, {1, 1, 1})}, 3, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  EXPECT_EQ(expect_conjugated(s, ghosts, 0.0), 3u + 7u);  // an edge (3 images), a corner (7)
  s.fill(2);
  ghosts.refresh(s.store, {s.tensor});
  expect_conjugated(s, ghosts, 0.0);
}

TEST(GhostTensor, EllipseWallMapsByTheTangentMirror) {
  // Points within R of the ellipse x^2/4 + y^2 = 1 at several angles, and one far inside.
  std::vector<std::array<double, 3>> points;
  for (int k = 0; k < 12; ++k) {
    const double angle = 0.5 + k * 0.5, inside = 0.9 + 0.005 * k;
    points.push_back({2.0 * inside * std::cos(angle), inside * std::sin(angle), 0});
  }
  points.push_back({0, 0, 0});
  TensorStore s(2, points, 0.3);
  const double lower[3] = {-3, -2, 0}, upper[3] = {3, 2, 0};
  GhostBoundary ghosts({ellipse_wall(0, 0, 2, 1)}, 2, lower, upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(expect_conjugated(s, ghosts, 1e-14), 12u);
  // L from the geometry alone: the mirror across the tangent, normal along ghost - source.
  const std::size_t real = s.store.real_count();
  for (std::size_t g = 0; g < s.store.ghost_count(); ++g) {
    const std::size_t k = ghosts.source(g);
    double n[2], length = 0;
    for (int a = 0; a < 2; ++a) {
      n[a] = s.store.component(s.store.position(), a)[real + g] - s.store.component(s.store.position(), a)[k];
      length += n[a] * n[a];
    }
    Matrix mirror{};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) mirror[r][c] = (r == c ? 1.0 : 0.0) - 2.0 * n[r] * n[c] / length;
    const Matrix expected = conjugate(mirror, s.tensor_at(k), 2), ghost = s.tensor_at(real + g);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(ghost[r][c], expected[r][c], 1e-12) << "ghost " << g;
  }
}

TEST(GhostTensor, PeriodicCopyCarriesTheTensorUnchanged) {
  TensorStore s(2, {{0.1, 0.5, 0}, {0.5, 0.5, 0}}, 0.25);
  GhostBoundary ghosts({axis_boundary(Boundary::Kind::Periodic, 0)}, 2, unit_lower, unit_upper);
  ghosts.rebuild(s.store, s.radius);
  ASSERT_EQ(s.store.ghost_count(), 1u);
  EXPECT_EQ(s.tensor_at(s.store.real_count()), s.tensor_at(0));
}

}  // namespace
}  // namespace seiche
