#pragma once
/// \brief An independent 1D finite-volume shallow-water solver for the dam-break baselines of
/// docs/numerics.md ("Accuracy baselines"): HLL flux (Harten, Lax & van Leer 1983) with Davis's
/// wave speed estimates, first order or MUSCL-Hancock (van Leer 1979; Toro 2009, sec. 14.4) with
/// the van Leer limiter on the conserved variables, explicit steps at a fixed CFL number,
/// reflective (closed) ends, flat bed. Not part of the product.
#include <functional>
#include <vector>

namespace seiche::reference {

enum class Fv1dScheme { FirstOrder, MusclHancock };

struct Fv1dSetup {
  int cells = 100;
  double length = 2.0;  ///< the domain [0, length]
  double cfl = 0.9;     ///< dt = cfl dx / max_i (|u_i| + c_i)
  double gravity = 9.81;
  Fv1dScheme scheme = Fv1dScheme::FirstOrder;
};

struct Fv1dResult {
  std::vector<double> edges;     ///< cells + 1 cell edges
  std::vector<double> depth;     ///< cell averages of h
  std::vector<double> velocity;  ///< (h u) / h per cell (0 where dry)
  int steps = 0;
  double time = 0.0;
};

/// \brief Runs from the cell averages of `initial_depth` (at rest) to `end_time`; the last step is
/// shortened to land on it.
Fv1dResult solve_shallow_water_1d(const Fv1dSetup& setup,
                                  const std::function<double(double)>& initial_depth,
                                  double end_time);

}  // namespace seiche::reference
