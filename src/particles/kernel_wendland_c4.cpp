/// \file
/// \brief Wendland C4 (Wendland 1995; normalisation from Dehnen & Aly 2012, table 1). With
/// q = 2r/R, t = (1 - q/2)_+:
///   2D/3D: W = a t^6 (35/12 q^2 + 3q + 1), a = 9/(4 pi h^2) = 9/(pi R^2) (2D),
///   495/(256 pi h^3) = 495/(32 pi R^3) (3D); 1D: W = (3/(4h)) t^5 (2q^2 + 2.5q + 1) = (3/(2R)) ...
/// Derivatives: d/dq [t^6 (35/12 q^2 + 3q + 1)] = -(14/3) q t^5 (1 + 2.5q),
///              d/dq [t^5 (2q^2 + 2.5q + 1)] = -3.5 q t^4 (1 + 2q).
#include <numbers>

#include "seiche/particles/kernel_definition.hpp"

namespace seiche::kernel_detail {
namespace {

SEICHE_KERNEL_SHAPE(WendlandC4, {
  template <int D>
  static constexpr double normalisation() {
    if constexpr (D == 1) return 3.0 / 2.0;
    if constexpr (D == 2) return 9.0 / std::numbers::pi;
    return 495.0 / (32.0 * std::numbers::pi);
  }
  template <int D>
  static double value(double q) {
    const double t = positive_part(1.0 - 0.5 * q);
    const double t2 = t * t;
    if constexpr (D == 1) return t2 * t2 * t * ((2.0 * q + 2.5) * q + 1.0);
    return t2 * t2 * t2 * ((35.0 / 12.0 * q + 3.0) * q + 1.0);
  }
  template <int D>
  static double gradient_over_q(double q) {
    const double t = positive_part(1.0 - 0.5 * q);
    const double t2 = t * t;
    if constexpr (D == 1) return -3.5 * t2 * t2 * (1.0 + 2.0 * q);
    return -(14.0 / 3.0) * t2 * t2 * t * (1.0 + 2.5 * q);
  }
});

}  // namespace

KernelEntry wendland_c4_entry() {
  return make_entry<WendlandC4>(KernelId::WendlandC4, "wendland_c4",
                                "Wendland C4 (smoother than C2, wider effective support)",
                                WendlandC4_source);
}

}  // namespace seiche::kernel_detail
