/// \file
/// \brief Quintic B-spline M6 (Schoenberg 1946; as used by Morris, Fox & Zhu 1997, eq. 23), support
/// 3h' with h' = R/3. With s = r/h' = 3r/R = 1.5 q:
///   f = (3 - s)_+^5 - 6 (2 - s)_+^5 + 15 (1 - s)_+^5,  W = sigma / h'^d f,
///   sigma = 1/120, 7/(478 pi), 1/(120 pi) in 1D, 2D, 3D, so C_d = sigma 3^d. (The 3D value often
///   quoted, 3/(359 pi), is off by 0.28 %: 4 pi int_0^3 s^2 f(s) ds = 4 pi (3^8 - 6 2^8 + 15)/168
///   = 120 pi, using int_0^a s^2 (a - s)^5 ds = a^8/168; the quadrature test confirms it.)
/// In q: f'(q)/q = 2.25 f'(s)/s. On s < 1 the sum in f'(s) cancels to
/// f'(s) = -5 (24 s - 24 s^3 + 10 s^4), so f'(s)/s = -5 (24 - 24 s^2 + 10 s^3), exact at s = 0.
#include <algorithm>
#include <numbers>

#include "seiche/particles/kernel_definition.hpp"

namespace seiche::kernel_detail {
namespace {

SEICHE_KERNEL_SHAPE(QuinticSpline, {
  template <int D>
  static constexpr double normalisation() {
    if constexpr (D == 1) return 3.0 / 120.0;
    if constexpr (D == 2) return 9.0 * 7.0 / (478.0 * std::numbers::pi);
    return 27.0 / (120.0 * std::numbers::pi);
  }
  template <int D>
  static double value(double q) {
    const double s = 1.5 * q;
    const double a = positive_part(3.0 - s), b = positive_part(2.0 - s), c = positive_part(1.0 - s);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c;
  }
  template <int D>
  static double gradient_over_q(double q) {
    const double s = 1.5 * q;
    const double a = positive_part(3.0 - s), b = positive_part(2.0 - s);
    const double a2 = a * a, b2 = b * b;
    const double near = -5.0 * (24.0 + s * s * (-24.0 + 10.0 * s));
    const double far = -5.0 * (a2 * a2 - 6.0 * b2 * b2) / std::max(s, 1.0);  // = s where used
    return 2.25 * (s < 1.0 ? near : far);
  }
});

}  // namespace

KernelEntry quintic_spline_entry() {
  return make_entry<QuinticSpline>(KernelId::QuinticSpline, "quintic_spline",
                                   "quintic B-spline M6 (support 3h' = R; close to a Gaussian)",
                                QuinticSpline_source);
}

}  // namespace seiche::kernel_detail
