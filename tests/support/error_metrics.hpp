#pragma once
/// \brief 1D error metrics of docs/numerics.md ("Accuracy baselines"): the L1 error of a particle
/// profile against an exact solution, the mean error L1 / L, the same for finite-volume cell
/// averages, and the threshold-crossing finder used for shock and front positions.
///
/// For particles the approximate profile is the piecewise-linear interpolant of the values sorted
/// by position, extended by its end values outside the particle range. The L1 integral is
/// evaluated by adaptive Simpson quadrature between break points (the particle positions and the
/// kinks or jumps of the exact solution the caller names), so it is exact to about 1e-12 whatever
/// the particle count.
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace seiche::test_support {

/// \brief The piecewise-linear interpolant through (position, value) pairs, sorted by position;
/// constant (the end value) outside the range of positions.
class PiecewiseLinear {
 public:
  /// Takes the pairs in any order; needs at least one pair and equal-sized spans.
  PiecewiseLinear(std::span<const double> positions, std::span<const double> values);

  double operator()(double x) const;
  const std::vector<double>& positions() const { return positions_; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> positions_;
  std::vector<double> values_;
};

/// \brief A 1D exact profile at a fixed time, e.g. `[&](double x) { return stoker.depth(x, t); }`.
using Profile = std::function<double(double)>;

/// \brief Integral over [begin, end] of |approximate(x) - exact(x)|. `exact_kinks` lists where the
/// exact profile is not smooth (StokerSolution::kinks); they become break points of the quadrature.
double l1_error(const PiecewiseLinear& approximate, const Profile& exact, double begin, double end,
                std::span<const double> exact_kinks = {});

/// \brief l1_error / (end - begin): the "mean depth error" of the PySPH table in docs/numerics.md.
double mean_error(const PiecewiseLinear& approximate, const Profile& exact, double begin,
                  double end, std::span<const double> exact_kinks = {});

/// \brief L1 of a finite-volume solution: cell i holds the constant `cell_averages[i]` on
/// [cell_edges[i], cell_edges[i + 1]]; integrated against `exact` over the cells.
double l1_error_cell_averages(std::span<const double> cell_edges,
                              std::span<const double> cell_averages, const Profile& exact,
                              std::span<const double> exact_kinks = {});

/// \brief Integral of a function over [begin, end] by adaptive Simpson quadrature with absolute
/// tolerance `tolerance` (exact for cubics; refines where the function has a kink or a jump).
double integrate_adaptive(const Profile& function, double begin, double end,
                          double tolerance = 1e-13);

enum class ScanDirection { FromLeft, FromRight };

/// \brief The first position, scanning the interpolant's nodes in `direction`, where it crosses
/// `level` (linear interpolation inside the crossing segment; a node exactly at the level counts).
/// Empty when it never crosses. Used for shock positions (level (h_m + hr)/2) and dry fronts.
std::optional<double> first_crossing(const PiecewiseLinear& profile, double level,
                                     ScanDirection direction = ScanDirection::FromLeft);

}  // namespace seiche::test_support
