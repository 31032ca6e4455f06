#pragma once
/// \file
/// \brief The figures a lake run is judged by (docs/numerics.md "What the lakes must show"),
/// measured on the particles of a frame: maximum speed, the least-squares plane of the surface, the
/// surface setup, and the stream function of the depth-integrated flow q = b v on a regular grid
/// interpolated from the particles (tests/support/stream_function.hpp), with its gyres.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "support/plane_fit.hpp"
#include "support/rings.hpp"
#include "support/stream_function.hpp"
#include "swe_run.hpp"

namespace seiche::swe_test {

/// \brief Speed, surface and circulation of one lake frame.
struct LakeFigures {
  double max_speed = 0.0;
  double eta_range = 0.0;  ///< max - min of eta over the particles
  test_support::PlaneFit plane;
  double psi_max = 0.0;  ///< m^3/s, > 0 counter-clockwise
  double psi_min = 0.0;
  std::vector<test_support::Gyre> gyres;
  std::vector<test_support::Island> islands;  ///< with psi on each island's shore
  test_support::GridScalarField psi;          ///< the stream function on its grid
};

/// \brief Where the lake is, for the stream-function grid and the plane fit.
struct LakeShape {
  double lower_x = 0.0, lower_y = 0.0, upper_x = 2000.0, upper_y = 2000.0;  ///< bounding box
  std::function<bool(double, double)> inside;  ///< true inside the basin
  /// Distance to the shore (positive inside), for choosing the plane-fit particles.
  std::function<double(double, double)> shore_distance;
};

LakeShape square_lake(double side);
LakeShape elliptic_lake(double semi_axis_x, double semi_axis_y);
/// A lake given by a shoreline's rings (tests/support/rings.hpp): its bounding box is the outer
/// ring's, so the stream-function grid is the grid reference's (bench/reference/lake_files.hpp).
LakeShape polygon_lake(const test_support::PolygonRing& outer,
                       const std::vector<test_support::PolygonRing>& islands);

/// \brief Measures a frame: the plane is fitted to the particles at least `plane_margin` from
/// the shore; psi is computed on a grid of `grid_spacing` with Shepard interpolation of radius
/// `interpolation_radius`; gyres are psi regions above `significance` of max |psi|.
LakeFigures measure_lake(const Frame& frame, const LakeShape& shape, double plane_margin,
                         double grid_spacing, double interpolation_radius,
                         double significance = 0.2);

/// \brief psi and gyres of a cell-centred field (the grid reference's own output).
void stream_function_figures(const test_support::GridVectorField& transport, double significance,
                             LakeFigures& figures);

/// The worst max_speed and max_surface_deviation over a run's output times (diagnostics.csv).
struct RestFigures {
  double worst_speed = 0, worst_deviation = 0;
};
/// Checks a run of 25 h with `output_times` rows in diagnostics.csv (the initial frame and
/// `frames` more: 11 for the lake cases' default of 10) and, at every output time, max_speed
/// below `speed_bound` and max_surface_deviation below `surface_bound` (each failure names its
/// time).
RestFigures expect_at_rest_every_frame(const RunResult& run, double speed_bound,
                                       double surface_bound, std::size_t output_times = 11);

/// \brief Expects |sph - grid| <= fraction |grid|, naming `what` and both values.
void expect_within(double sph, double grid, double fraction, const char* what);

/// \brief Expects diagnostics.csv's confined_particles to be 0 at every output time.
void expect_no_confinement(const RunResult& run);

/// \brief Writes psi per wet cell as CSV (x, y, psi), for the plotting scripts.
void write_psi(const test_support::GridScalarField& psi, const std::string& path);

}  // namespace seiche::swe_test
