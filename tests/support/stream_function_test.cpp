// Stream function and gyre count against flows derived from a known stream function
// (q_x = d psi/dy, q_y = -d psi/dx), and the Shepard gridding against fields it must reproduce.
#include "support/stream_function.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace seiche::test_support {
namespace {

constexpr double kLength = 2000.0;

using Psi = std::function<double(double, double)>;

/// Transport sampled at the cell centres of an n x n grid on the square, from psi by central
/// differences with a tiny step (so the test does not share the solver's discretisation).
GridVectorField transport_from(const Psi& psi, int n) {
  const RegularGrid grid{0.0, 0.0, kLength / n, n, n};
  GridVectorField field{grid, std::vector<std::uint8_t>(grid.size(), 1),
                        std::vector<double>(grid.size()), std::vector<double>(grid.size())};
  const double step = 1e-3;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = grid.centre_x(i), y = grid.centre_y(j);
      field.x[grid.index(i, j)] = (psi(x, y + step) - psi(x, y - step)) / (2 * step);
      field.y[grid.index(i, j)] = -(psi(x + step, y) - psi(x - step, y)) / (2 * step);
    }
  return field;
}

double max_error(const GridScalarField& computed, const Psi& exact) {
  double error = 0.0;
  for (int j = 0; j < computed.grid.ny; ++j)
    for (int i = 0; i < computed.grid.nx; ++i)
      error =
          std::max(error, std::abs(computed.values[computed.grid.index(i, j)] -
                                   exact(computed.grid.centre_x(i), computed.grid.centre_y(j))));
  return error;
}

const Psi kSingleGyre = [](double x, double y) {
  return std::sin(M_PI * x / kLength) * std::sin(M_PI * y / kLength);
};
const Psi kDoubleGyre = [](double x, double y) {
  return std::sin(2 * M_PI * x / kLength) * std::sin(M_PI * y / kLength);
};

TEST(MetricStreamFunction, SingleGyreConvergesAtSecondOrderToTheExactStreamFunction) {
  const double coarse = max_error(stream_function(transport_from(kSingleGyre, 32)), kSingleGyre);
  const double fine = max_error(stream_function(transport_from(kSingleGyre, 64)), kSingleGyre);
  EXPECT_LT(fine, 0.01);          // 1 % of the peak on 64 cells
  EXPECT_GT(coarse / fine, 3.5);  // second order: the ratio tends to 4
}

TEST(MetricStreamFunction, SolidBodyRotationInADiscIsPositiveCounterClockwise) {
  // q = (-Y, X) about the centre: psi = (R^2 - r^2) / 2 > 0, zero on the shore r = R.
  const int n = 80;
  const double radius = 900.0, centre = 1000.0;
  const RegularGrid grid{0.0, 0.0, kLength / n, n, n};
  GridVectorField field{grid, std::vector<std::uint8_t>(grid.size(), 0),
                        std::vector<double>(grid.size(), 0.0),
                        std::vector<double>(grid.size(), 0.0)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double dx = grid.centre_x(i) - centre, dy = grid.centre_y(j) - centre;
      if (dx * dx + dy * dy >= radius * radius) continue;
      field.wet[grid.index(i, j)] = 1;
      field.x[grid.index(i, j)] = -dy;
      field.y[grid.index(i, j)] = dx;
    }
  const auto psi = stream_function(field);
  const auto gyres = find_gyres(psi);
  ASSERT_EQ(gyres.size(), 1u);
  EXPECT_EQ(gyres[0].sign, +1);
  // Peak R^2 / 2 at the centre; the staircase shore costs O(dx) in the boundary position.
  EXPECT_NEAR(gyres[0].extremum / (radius * radius / 2), 1.0, 2.0 * grid.spacing / radius);
  EXPECT_NEAR(gyres[0].x, centre, grid.spacing);
  EXPECT_NEAR(gyres[0].y, centre, grid.spacing);
}

TEST(MetricGyres, DoubleGyreHasTwoOppositeGyresAtTheQuarterPoints) {
  const auto gyres = find_gyres(stream_function(transport_from(kDoubleGyre, 64)));
  ASSERT_EQ(gyres.size(), 2u);
  const Gyre& positive = gyres[0].sign > 0 ? gyres[0] : gyres[1];
  const Gyre& negative = gyres[0].sign > 0 ? gyres[1] : gyres[0];
  EXPECT_EQ(positive.sign, +1);
  EXPECT_EQ(negative.sign, -1);
  const double cell = kLength / 64;
  EXPECT_NEAR(positive.x, kLength / 4, cell);
  EXPECT_NEAR(negative.x, 3 * kLength / 4, cell);
  EXPECT_NEAR(positive.y, kLength / 2, cell);
  EXPECT_NEAR(positive.extremum, 1.0, 0.01);
  EXPECT_NEAR(negative.extremum, -1.0, 0.01);
}

TEST(MetricGyres, NoFlowHasNoGyreAndWeakEddiesBelowTheThresholdAreIgnored) {
  const RegularGrid grid{0.0, 0.0, 1.0, 4, 4};
  GridScalarField flat{grid, std::vector<std::uint8_t>(grid.size(), 1),
                       std::vector<double>(grid.size(), 0.0), {}};
  EXPECT_TRUE(find_gyres(flat).empty());
  flat.values[grid.index(1, 1)] = 1.0;
  flat.values[grid.index(3, 3)] = -0.1;  // 10 % of the peak: below the 20 % significance
  const auto gyres = find_gyres(flat);
  ASSERT_EQ(gyres.size(), 1u);
  EXPECT_EQ(gyres[0].sign, +1);
  EXPECT_EQ(find_gyres(flat, 0.05).size(), 2u);
}

TEST(MetricGyres, ProminenceCountsTwoPeaksWhateverTheHeightOfTheSaddleBetweenThem) {
  // Two counter-clockwise peaks, 1.0 and 0.6, joined by a ridge at 0.3 (above 20 % of the peak,
  // so the region rule sees one gyre), a clockwise one of -0.5 apart, and a bump of 0.05 on
  // the ridge (prominence 0.05: not a gyre).
  const RegularGrid grid{0.0, 0.0, 1.0, 9, 3};
  GridScalarField field{grid, std::vector<std::uint8_t>(grid.size(), 1),
                        std::vector<double>(grid.size(), 0.0), {}};
  const double row[9] = {1.0, 0.3, 0.35, 0.3, 0.6, 0.0, -0.2, -0.5, -0.2};
  for (int i = 0; i < 9; ++i) field.values[grid.index(i, 1)] = row[i];
  EXPECT_EQ(find_gyres(field).size(), 2u);
  const auto gyres = find_prominent_gyres(field);
  ASSERT_EQ(gyres.size(), 3u);
  EXPECT_EQ(gyres[0].sign, +1);
  EXPECT_DOUBLE_EQ(gyres[0].extremum, 1.0);
  EXPECT_DOUBLE_EQ(gyres[1].extremum, 0.6);  // prominence 0.6 - 0.3 = 0.3 of the largest
  EXPECT_EQ(gyres[1].x, grid.centre_x(4));
  EXPECT_EQ(gyres[2].sign, -1);
  EXPECT_DOUBLE_EQ(gyres[2].extremum, -0.5);
  EXPECT_EQ(find_prominent_gyres(field, 0.31).size(), 2u);  // the 0.6 peak's 0.3 is below
  EXPECT_EQ(find_prominent_gyres(field, 0.04).size(), 4u);  // the bump's 0.05 is above
}

TEST(MetricShepard, ReproducesConstantsEverywhereAndLinearFieldsAtSymmetricPoints) {
  // Particles on a lattice whose points are the grid's cell corners: each cell centre sees a
  // symmetric neighbourhood, so the normalised weights reproduce linear fields there.
  const double spacing = 20.0;
  std::vector<double> x, y, linear, constant;
  for (int j = 0; j <= 50; ++j)
    for (int i = 0; i <= 50; ++i) {
      x.push_back(i * spacing);
      y.push_back(j * spacing);
      linear.push_back(3.0 + 0.01 * x.back() - 0.02 * y.back());
      constant.push_back(0.25);
    }
  const RegularGrid grid{0.0, 0.0, spacing, 50, 50};
  const auto field = interpolate_to_grid(x, y, linear, constant, grid, 3.0 * spacing);
  for (int j = 3; j < 47; ++j)
    for (int i = 3; i < 47; ++i) {
      const std::size_t c = grid.index(i, j);
      ASSERT_TRUE(field.wet[c]);
      EXPECT_NEAR(field.x[c], 3.0 + 0.01 * grid.centre_x(i) - 0.02 * grid.centre_y(j), 1e-12);
      EXPECT_NEAR(field.y[c], 0.25, 1e-15);
    }
}

TEST(MetricShepard, MaskExcludesCellsOutsideTheLakeAndFarFromParticles) {
  const std::vector<double> x{10.0}, y{10.0}, v{1.0};
  const RegularGrid grid{0.0, 0.0, 10.0, 4, 4};
  const auto field =
      interpolate_to_grid(x, y, v, v, grid, 15.0, [](double px, double) { return px < 10.0; });
  EXPECT_TRUE(field.wet[grid.index(0, 0)]);   // centre (5, 5): near and inside
  EXPECT_FALSE(field.wet[grid.index(1, 1)]);  // centre (15, 15): near but outside the mask
  EXPECT_FALSE(field.wet[grid.index(0, 3)]);  // centre (5, 35): too far from the particle
}

TEST(MetricGyres, ParticleSampledDoubleGyreIsFoundThroughTheWholePipeline) {
  // Jittered particles carrying the double gyre's transport, gridded, then psi and its gyres.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> jitter(-5.0, 5.0);
  std::vector<double> x, y, qx, qy;
  const double step = 1e-3;
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i) {
      const double px = 20.0 + 40.0 * i + jitter(random), py = 20.0 + 40.0 * j + jitter(random);
      x.push_back(px);
      y.push_back(py);
      qx.push_back((kDoubleGyre(px, py + step) - kDoubleGyre(px, py - step)) / (2 * step));
      qy.push_back(-(kDoubleGyre(px + step, py) - kDoubleGyre(px - step, py)) / (2 * step));
    }
  const RegularGrid grid{0.0, 0.0, 40.0, 50, 50};
  const auto gyres = find_gyres(stream_function(interpolate_to_grid(x, y, qx, qy, grid, 100.0)));
  ASSERT_EQ(gyres.size(), 2u);
  EXPECT_EQ(gyres[0].sign * gyres[1].sign, -1);
  const Gyre& positive = gyres[0].sign > 0 ? gyres[0] : gyres[1];
  EXPECT_NEAR(positive.x, kLength / 4, 2 * grid.spacing);
}

}  // namespace
}  // namespace seiche::test_support
