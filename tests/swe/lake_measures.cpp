#include "lake_measures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace seiche::swe_test {

LakeShape square_lake(double side) {
  LakeShape shape;
  shape.upper_x = shape.upper_y = side;
  shape.inside = [side](double x, double y) { return x > 0 && x < side && y > 0 && y < side; };
  shape.shore_distance = [side](double x, double y) {
    return std::min(std::min(x, side - x), std::min(y, side - y));
  };
  return shape;
}

LakeShape elliptic_lake(double a, double c) {
  LakeShape shape;
  shape.lower_x = -a;
  shape.lower_y = -c;
  shape.upper_x = a;
  shape.upper_y = c;
  shape.inside = [a, c](double x, double y) { return (x / a) * (x / a) + (y / c) * (y / c) < 1; };
  // First-order distance to the ellipse, (1 - F) / |grad F| with F = (x/a)^2 + (y/c)^2 scaled
  // to a length: exact on the ellipse and accurate to O(d^2) near it, which is where it is used.
  shape.shore_distance = [a, c](double x, double y) {
    const double f = std::sqrt((x / a) * (x / a) + (y / c) * (y / c));
    const double gradient = std::hypot(x / (a * a), y / (c * c)) / std::max(f, 1e-12);
    return (1 - f) / std::max(gradient, 1e-12);
  };
  return shape;
}

LakeShape polygon_lake(const test_support::PolygonRing& outer,
                       const std::vector<test_support::PolygonRing>& islands) {
  LakeShape shape;
  shape.lower_x = shape.upper_x = outer.at(0)[0];
  shape.lower_y = shape.upper_y = outer.at(0)[1];
  for (const auto& p : outer) {
    shape.lower_x = std::min(shape.lower_x, p[0]);
    shape.upper_x = std::max(shape.upper_x, p[0]);
    shape.lower_y = std::min(shape.lower_y, p[1]);
    shape.upper_y = std::max(shape.upper_y, p[1]);
  }
  shape.inside = [outer, islands](double x, double y) {
    return test_support::inside_rings(outer, islands, x, y);
  };
  shape.shore_distance = [outer, islands](double x, double y) {
    return test_support::signed_shore_distance(outer, islands, x, y);
  };
  return shape;
}

void stream_function_figures(const test_support::GridVectorField& transport, double significance,
                             LakeFigures& figures) {
  const test_support::GridScalarField psi = test_support::stream_function(transport);
  figures.psi_max = 0.0;
  figures.psi_min = 0.0;
  for (std::size_t k = 0; k < psi.values.size(); ++k) {
    if (!psi.wet[k]) continue;
    figures.psi_max = std::max(figures.psi_max, psi.values[k]);
    figures.psi_min = std::min(figures.psi_min, psi.values[k]);
  }
  figures.gyres = test_support::find_gyres(psi, significance);
  figures.islands = psi.islands;
  figures.psi = psi;
}

LakeFigures measure_lake(const Frame& frame, const LakeShape& shape, double plane_margin,
                         double grid_spacing, double interpolation_radius, double significance) {
  LakeFigures figures;
  const std::vector<double>& eta = frame.scalar.at("eta");
  const std::vector<double>& depth = frame.scalar.at("b");
  const auto& velocity = frame.vector.at("v");
  double eta_low = std::numeric_limits<double>::infinity(), eta_high = -eta_low;
  std::vector<double> x, y, qx, qy, fit_x, fit_y, fit_eta;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double px = frame.position[i][0], py = frame.position[i][1];
    figures.max_speed = std::max(figures.max_speed, std::hypot(velocity[i][0], velocity[i][1]));
    eta_low = std::min(eta_low, eta[i]);
    eta_high = std::max(eta_high, eta[i]);
    x.push_back(px);
    y.push_back(py);
    qx.push_back(depth[i] * velocity[i][0]);
    qy.push_back(depth[i] * velocity[i][1]);
    if (shape.shore_distance(px, py) >= plane_margin) {
      fit_x.push_back(px);
      fit_y.push_back(py);
      fit_eta.push_back(eta[i]);
    }
  }
  figures.eta_range = eta_high - eta_low;
  if (fit_x.size() >= 3) figures.plane = test_support::fit_plane(fit_x, fit_y, fit_eta);

  test_support::RegularGrid grid;
  grid.spacing = grid_spacing;
  grid.origin_x = shape.lower_x;
  grid.origin_y = shape.lower_y;
  grid.nx = static_cast<int>(std::ceil((shape.upper_x - shape.lower_x) / grid_spacing));
  grid.ny = static_cast<int>(std::ceil((shape.upper_y - shape.lower_y) / grid_spacing));
  const test_support::GridVectorField transport =
      test_support::interpolate_to_grid(x, y, qx, qy, grid, interpolation_radius, shape.inside);
  stream_function_figures(transport, significance, figures);
  return figures;
}

RestFigures expect_at_rest_every_frame(const RunResult& run, double speed_bound,
                                       double surface_bound, std::size_t output_times) {
  const Table diagnostics = read_table(run.folder + "/diagnostics.csv");
  const auto t = diagnostics.column("t");
  const auto speed = diagnostics.column("max_speed");
  const auto deviation = diagnostics.column("max_surface_deviation");
  RestFigures figures;
  EXPECT_EQ(t.size(), output_times);
  if (t.empty()) return figures;
  EXPECT_NEAR(t.back(), 25 * 3600.0, 1e-6);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_LT(speed[k], speed_bound) << "t = " << t[k];
    EXPECT_LT(deviation[k], surface_bound) << "t = " << t[k];
    figures.worst_speed = std::max(figures.worst_speed, speed[k]);
    figures.worst_deviation = std::max(figures.worst_deviation, deviation[k]);
  }
  return figures;
}

void expect_within(double sph, double grid, double fraction, const char* what) {
  EXPECT_LE(std::abs(sph - grid), fraction * std::abs(grid))
      << what << ": SPH " << sph << ", grid " << grid;
}

void expect_no_confinement(const RunResult& run) {
  const Table diagnostics = read_table(run.folder + "/diagnostics.csv");
  for (double confined : diagnostics.column("confined_particles")) EXPECT_EQ(confined, 0.0);
}

void write_psi(const test_support::GridScalarField& psi, const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr) << path;
  std::fprintf(file, "x,y,psi\n");
  for (int j = 0; j < psi.grid.ny; ++j)
    for (int i = 0; i < psi.grid.nx; ++i)
      if (psi.wet[psi.grid.index(i, j)])
        std::fprintf(file, "%.10g,%.10g,%.10g\n", psi.grid.centre_x(i), psi.grid.centre_y(j),
                     psi.values[psi.grid.index(i, j)]);
  std::fclose(file);
}

}  // namespace seiche::swe_test
