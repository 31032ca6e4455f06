/// \file
/// \brief Cubic B-spline (Monaghan & Lattanzio 1985; Monaghan 1992, eq. 2.6). With q = 2r/R:
///   f(q) = (2 - q)_+^3 / 4 - (1 - q)_+^3, i.e. 1 - 1.5 q^2 + 0.75 q^3 on [0, 1) and
///   (2 - q)^3 / 4 on [1, 2); W = sigma / h^d f(q), sigma = 2/3, 10/(7 pi), 1/pi in 1D, 2D, 3D,
///   so C_d = sigma 2^d = 4/3, 40/(7 pi), 8/pi. f'(q)/q = -3 + 2.25 q on [0, 1) (the expanded
///   form, exact at q = 0) and -0.75 (2 - q)^2 / q on [1, 2). Prone to the pairing instability.
#include <algorithm>
#include <numbers>

#include "seiche/particles/kernel_definition.hpp"

namespace seiche::kernel_detail {
namespace {

SEICHE_KERNEL_SHAPE(CubicSpline, {
  template <int D>
  static constexpr double normalisation() {
    if constexpr (D == 1) return 4.0 / 3.0;
    if constexpr (D == 2) return 40.0 / (7.0 * std::numbers::pi);
    return 8.0 / std::numbers::pi;
  }
  template <int D>
  static double value(double q) {
    const double outer = positive_part(2.0 - q);
    const double inner = positive_part(1.0 - q);
    return 0.25 * outer * outer * outer - inner * inner * inner;
  }
  template <int D>
  static double gradient_over_q(double q) {
    const double outer = positive_part(2.0 - q);
    const double near = -3.0 + 2.25 * q;
    const double far = -0.75 * outer * outer / std::max(q, 1.0);  // max(q, 1) = q where used
    return q < 1.0 ? near : far;
  }
});

}  // namespace

KernelEntry cubic_spline_entry() {
  return make_entry<CubicSpline>(KernelId::CubicSpline, "cubic_spline",
                                 "cubic B-spline M4 (classic SPH; has the pairing instability)",
                                CubicSpline_source);
}

}  // namespace seiche::kernel_detail
