#include "reference/lake_summary.hpp"

#include <algorithm>
#include <cmath>

#include "support/plane_fit.hpp"

namespace seiche::reference {

LakeSummary summarise_lake(const LakeSetup& setup, const LakeFields& fields) {
  LakeSummary summary;
  const auto& grid = fields.grid;
  test_support::GridVectorField transport{grid, fields.wet, std::vector<double>(grid.size(), 0.0),
                                          std::vector<double>(grid.size(), 0.0)};
  std::vector<double> x, y, eta;
  double eta_low = 1e300, eta_high = -1e300;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t c = grid.index(i, j);
      if (!fields.wet[c]) continue;
      summary.max_speed = std::max(summary.max_speed, std::hypot(fields.vx[c], fields.vy[c]));
      transport.x[c] = fields.b[c] * fields.vx[c];
      transport.y[c] = fields.b[c] * fields.vy[c];
      x.push_back(grid.centre_x(i));
      y.push_back(grid.centre_y(j));
      eta.push_back(fields.eta[c]);
      eta_low = std::min(eta_low, fields.eta[c]);
      eta_high = std::max(eta_high, fields.eta[c]);
    }
  const auto psi = test_support::stream_function(transport);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    summary.psi_max = std::max(summary.psi_max, psi.values[c]);
    summary.psi_min = std::min(summary.psi_min, psi.values[c]);
  }
  summary.gyres = test_support::find_gyres(psi);
  summary.islands = psi.islands;
  summary.psi = psi.values;
  const auto plane = test_support::fit_plane(x, y, eta);
  summary.slope_x = plane.slope[0];
  summary.slope_y = plane.slope[1];
  summary.eta_range = eta_high - eta_low;
  // The chord through the lake's centre along the wind: its ends are on the shore.
  const double wind = std::hypot(setup.wind_x, setup.wind_y);
  if (wind > 0.0) {
    const double ux = setup.wind_x / wind, uy = setup.wind_y / wind;
    double half_length;
    if (setup.bed == LakeBed::Files) {
      // A lake from files: its extent along the wind, over the wet cells' faces.
      double low = 1e300, high = -1e300;
      for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
          if (!fields.wet[grid.index(i, j)]) continue;
          const double along = grid.centre_x(i) * ux + grid.centre_y(j) * uy;
          low = std::min(low, along);
          high = std::max(high, along);
        }
      half_length = 0.5 * (high - low + grid.spacing);
    } else if (setup.bed == LakeBed::Ellipse) {
      half_length = 1.0 / std::sqrt(ux * ux / (700.0 * 700.0) + uy * uy / (1250.0 * 1250.0));
    } else {
      half_length = 1000.0 / std::max(std::abs(ux), std::abs(uy));
    }
    summary.chord_setup = 2.0 * half_length * (plane.slope[0] * ux + plane.slope[1] * uy);
  }
  return summary;
}

}  // namespace seiche::reference
