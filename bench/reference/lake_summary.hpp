#pragma once
/// \brief The figures a lake run is judged by (docs/numerics.md "What the lakes must show"):
/// maximum speed, stream-function extrema and gyres (tests/support/stream_function), the
/// least-squares surface plane and the surface setup along the wind's chord through the lake's
/// centre.
#include <vector>

#include "reference/lake_grid.hpp"
#include "support/stream_function.hpp"

namespace seiche::reference {

struct LakeSummary {
  double max_speed = 0.0;
  double psi_max = 0.0;  ///< m^3/s; > 0 counter-clockwise
  double psi_min = 0.0;
  std::vector<test_support::Gyre> gyres;
  std::vector<test_support::Island> islands;  ///< with psi on each island's shore
  std::vector<double> psi;                    ///< per cell of the fields' grid (0 on dry cells)
  double slope_x = 0.0;  ///< least-squares plane of eta
  double slope_y = 0.0;
  double eta_range = 0.0;    ///< max - min of eta over the wet cells
  double chord_setup = 0.0;  ///< plane(downwind end) - plane(upwind end) along the wind chord
                             ///< through the centre (a lake from files: its extent along the wind)
};

LakeSummary summarise_lake(const LakeSetup& setup, const LakeFields& fields);

}  // namespace seiche::reference
