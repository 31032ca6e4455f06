#pragma once
/// \brief Least-squares plane through scattered samples (x, y, value): the surface slope of a
/// lake (docs/numerics.md: the flat lake's steady surface is a plane of slope k_v |w| w / (g b0)).
#include <array>
#include <span>

namespace seiche::test_support {

/// \brief value ~ intercept + slope[0] (x - centroid_x) + slope[1] (y - centroid_y).
struct PlaneFit {
  double intercept = 0.0;            ///< the fitted value at the samples' centroid
  std::array<double, 2> slope{};     ///< the gradient (d/dx, d/dy)
  std::array<double, 2> centroid{};  ///< mean (x, y) of the samples
  double rms_residual = 0.0;         ///< root mean square of value - plane
};

/// \brief Ordinary least squares over centred coordinates (well conditioned for kilometre-sized
/// coordinates). Needs at least three samples not on one line; throws std::invalid_argument else.
PlaneFit fit_plane(std::span<const double> x, std::span<const double> y,
                   std::span<const double> value);

}  // namespace seiche::test_support
