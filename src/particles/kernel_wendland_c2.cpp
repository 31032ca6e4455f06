/// \file
/// \brief Wendland C2 (Wendland 1995), the seed paper's kernel. With q = 2r/R, t = (1 - q/2)_+:
///   2D/3D: W = a t^4 (2q + 1), a = 7/(4 pi h^2) = 7/(pi R^2) (2D), 21/(16 pi h^3) = 21/(2 pi R^3)
///   (3D); 1D: W = (5/(8h)) t^3 (1.5q + 1) = (5/(4R)) t^3 (1.5q + 1) (Dehnen & Aly 2012, table 1;
///   docs/numerics.md). Derivatives: d/dq [t^4 (2q+1)] = -5 q t^3, d/dq [t^3 (1.5q+1)] = -3 q t^2.
#include <numbers>

#include "seiche/particles/kernel_definition.hpp"

namespace seiche::kernel_detail {
namespace {

SEICHE_KERNEL_SHAPE(WendlandC2, {
  template <int D>
  static constexpr double normalisation() {
    if constexpr (D == 1) return 5.0 / 4.0;
    if constexpr (D == 2) return 7.0 / std::numbers::pi;
    return 21.0 / (2.0 * std::numbers::pi);
  }
  template <int D>
  static double value(double q) {
    const double t = positive_part(1.0 - 0.5 * q);
    if constexpr (D == 1) return t * t * t * (1.5 * q + 1.0);
    return t * t * t * t * (2.0 * q + 1.0);
  }
  template <int D>
  static double gradient_over_q(double q) {
    const double t = positive_part(1.0 - 0.5 * q);
    if constexpr (D == 1) return -3.0 * t * t;
    return -5.0 * t * t * t;
  }
});

}  // namespace

KernelEntry wendland_c2_entry() {
  return make_entry<WendlandC2>(KernelId::WendlandC2, "wendland_c2",
                                "Wendland C2 (the seed paper's kernel; no pairing instability)",
                                WendlandC2_source);
}

}  // namespace seiche::kernel_detail
