// The stream function around islands against flows in an annulus whose stream function is known
// in closed form (r1 the island's radius, r2 the shore's, centred in the grid):
// - the potential vortex q = G/(2 pi r) e_theta: curl-free, so psi solves laplace(psi) = 0 and is
//   all boundary values: psi = (G/2pi) ln(r2/r), the island at (G/2pi) ln(r2/r1);
// - solid-body rotation q = W r e_theta: psi = W (r2^2 - r^2)/2, the island at W (r2^2 - r1^2)/2.
// psi > 0 counter-clockwise (stream_function.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "support/stream_function.hpp"

namespace seiche::test_support {
namespace {

constexpr double kSide = 2000.0, kCentre = 1000.0, kIsland = 300.0, kShore = 900.0;

using Velocity = std::function<void(double, double, double&, double&)>;  // (X, Y) -> (qx, qy)

/// The annulus kIsland < r < kShore on an n x n grid (a cell is wet when its centre is in it),
/// with the transport `q` of (X, Y) = position relative to the centre.
GridVectorField annulus(int n, const Velocity& q, double island_centre_x = kCentre) {
  const RegularGrid grid{0.0, 0.0, kSide / n, n, n};
  GridVectorField field{grid, std::vector<std::uint8_t>(grid.size(), 0),
                        std::vector<double>(grid.size(), 0.0),
                        std::vector<double>(grid.size(), 0.0)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = grid.centre_x(i) - kCentre, y = grid.centre_y(j) - kCentre;
      const double r = std::hypot(x, y);
      if (r >= kShore || std::hypot(grid.centre_x(i) - island_centre_x, y) <= kIsland) continue;
      const std::size_t c = grid.index(i, j);
      field.wet[c] = 1;
      q(x, y, field.x[c], field.y[c]);
    }
  return field;
}

constexpr double kCirculation = 2 * M_PI * 50.0;  // G: q = 50 m^3/s / r e_theta
const Velocity kVortex = [](double x, double y, double& qx, double& qy) {
  const double r2 = x * x + y * y;
  qx = -kCirculation / (2 * M_PI) * y / r2;
  qy = kCirculation / (2 * M_PI) * x / r2;
};
double vortex_psi(double r) { return kCirculation / (2 * M_PI) * std::log(kShore / r); }

constexpr double kRate = 1e-4;  // W, 1/s
const Velocity kClockwiseBody = [](double x, double y, double& qx, double& qy) {
  qx = kRate * y;
  qy = -kRate * x;
};

double max_field_error(const GridScalarField& psi, const std::function<double(double)>& exact) {
  double error = 0.0;
  for (int j = 0; j < psi.grid.ny; ++j)
    for (int i = 0; i < psi.grid.nx; ++i) {
      const std::size_t c = psi.grid.index(i, j);
      if (!psi.wet[c]) continue;
      const double r = std::hypot(psi.grid.centre_x(i) - kCentre, psi.grid.centre_y(j) - kCentre);
      error = std::max(error, std::abs(psi.values[c] - exact(r)));
    }
  return error;
}

TEST(MetricStreamFunctionIslands, PotentialVortexGivesTheIslandTheNetTransportAcrossTheAnnulus) {
  const GridScalarField psi = stream_function(annulus(100, kVortex));
  ASSERT_EQ(psi.islands.size(), 1u);
  const Island& island = psi.islands[0];
  EXPECT_NEAR(island.x, kCentre, 1e-9);
  EXPECT_NEAR(island.y, kCentre, 1e-9);
  EXPECT_GT(island.cuts, 4 * 20);  // every row and column through the island, both ways
  const double exact = vortex_psi(kIsland);
  std::printf("potential vortex, 100 cells: island psi %.4f (exact %.4f), spread of the cuts "
              "%.4f, largest field error %.4f\n",
              island.psi, exact, island.spread, max_field_error(psi, vortex_psi));
  // A cut spans the staircase from the island's cell faces to the shore's: each end is off by up
  // to half a cell, so a single cut is within q(r1) dx of the exact value; the mean over cuts
  // much closer.
  const double one_cut = kCirculation / (2 * M_PI * kIsland) * psi.grid.spacing;
  EXPECT_NEAR(island.psi, exact, 0.25 * one_cut);
  EXPECT_LT(island.spread, 2 * one_cut);
  // Without the island's value the field would be 0 (curl-free, zero boundary values).
  EXPECT_LT(max_field_error(psi, vortex_psi), 0.05 * exact);
}

TEST(MetricStreamFunctionIslands, PotentialVortexIslandValueConvergesWithTheGrid) {
  const double exact = vortex_psi(kIsland);
  const double coarse = std::abs(stream_function(annulus(50, kVortex)).islands.at(0).psi - exact);
  const double fine = std::abs(stream_function(annulus(200, kVortex)).islands.at(0).psi - exact);
  std::printf("potential vortex island error: %.4g at 50 cells, %.4g at 200\n", coarse, fine);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 0.01 * exact);
}

TEST(MetricStreamFunctionIslands, ClockwiseSolidBodyRotationGivesANegativeIslandValue) {
  const GridScalarField psi = stream_function(annulus(100, kClockwiseBody));
  ASSERT_EQ(psi.islands.size(), 1u);
  const double exact = -kRate * (kShore * kShore - kIsland * kIsland) / 2;
  const auto exact_field = [](double r) { return -kRate * (kShore * kShore - r * r) / 2; };
  std::printf("clockwise solid body, 100 cells: island psi %.2f (exact %.2f), field error %.2f\n",
              psi.islands[0].psi, exact, max_field_error(psi, exact_field));
  const double one_cut = kRate * (kShore + kIsland) * psi.grid.spacing;  // q at both ends
  EXPECT_NEAR(psi.islands[0].psi, exact, 0.25 * one_cut);
  EXPECT_LT(max_field_error(psi, exact_field), 0.02 * std::abs(exact_field(0.0)));
  const auto gyres = find_gyres(psi);
  ASSERT_EQ(gyres.size(), 1u);  // one ring of clockwise circulation around the island
  EXPECT_EQ(gyres[0].sign, -1);
}

TEST(MetricStreamFunctionIslands, LandThatReachesTheGridsEdgeIsShoreNotAnIsland) {
  // The disc of radius kIsland moved onto the grid's west edge: a headland of the outer land.
  GridVectorField field = annulus(100, kVortex, 0.0);
  const GridScalarField psi = stream_function(field);
  EXPECT_TRUE(psi.islands.empty());
  // A lake without islands is solved as before: psi = 0 on every shore face.
  for (std::size_t c = 0; c < psi.values.size(); ++c)
    if (!psi.wet[c]) {
      EXPECT_EQ(psi.values[c], 0.0);
    }
}

TEST(MetricStreamFunctionIslands, ACutThatEndsOnAnotherIslandIsNotCounted) {
  // A second, small island east of the first: in every row that crosses it, the big island's
  // eastward cut ends on it and is left out.
  GridVectorField field = annulus(100, kVortex);
  const RegularGrid& grid = field.grid;
  int shared_rows = 0;
  for (int j = 0; j < grid.ny; ++j) {
    bool crossed = false;
    for (int i = 0; i < grid.nx; ++i)
      if (std::hypot(grid.centre_x(i) - 1500.0, grid.centre_y(j) - kCentre) < 100.0) {
        field.wet[grid.index(i, j)] = 0;
        crossed = true;
      }
    shared_rows += crossed;
  }
  ASSERT_GT(shared_rows, 0);
  const std::vector<Island> islands = find_islands(field);
  ASSERT_EQ(islands.size(), 2u);
  const Island& big = islands[0].cells.size() > islands[1].cells.size() ? islands[0] : islands[1];
  const std::vector<Island> alone = find_islands(annulus(100, kVortex));
  EXPECT_EQ(big.cuts, alone.at(0).cuts - shared_rows);
}

}  // namespace
}  // namespace seiche::test_support
