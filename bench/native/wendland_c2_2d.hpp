#pragma once
/// \file
/// \brief The Wendland C2 kernel in 2D written out for the hand-written steps (docs/numerics.md,
/// "Kernel"; Wendland 1995): with q = 2r/R and t = (1 - q/2)_+,
///   W = (7/(pi R^2)) t^4 (2q + 1),   F = (1/r) dW/dr = 4 (7/(pi R^4)) (-5 t^3),
/// so grad_i W_ij = F (x_i - x_j). Per particle i the caller computes 1/R_i once and the two
/// scales below; per pair only q, t and a few products remain. The products are grouped as the
/// library's kernels group them (src/particles/seiche/particles/kernel_definition.hpp), so both round alike.
#include <algorithm>
#include <numbers>

namespace seiche::bench::wendland_c2_2d {

constexpr double kNormalisation = 7.0 / std::numbers::pi;

/// 7/(pi R^2) from 1/R; W = value_scale * value(t, q).
inline double value_scale(double inverse_radius) {
  return kNormalisation * (inverse_radius * inverse_radius);
}
/// 4 * 7/(pi R^4) from 1/R; F = gradient_scale * gradient_over_q(t).
inline double gradient_scale(double inverse_radius) {
  return 4.0 * kNormalisation *
         (inverse_radius * (inverse_radius * (inverse_radius * inverse_radius)));
}
inline double value(double t, double q) {
  return t * t * t * t * (2.0 * q + 1.0);
}
inline double gradient_over_q(double t) {
  return -5.0 * t * t * t;
}
/// t = (1 - q/2)_+ at distance r, q = 2 r / R.
inline double support_fraction(double distance, double inverse_radius) {
  return std::max(1.0 - distance * inverse_radius, 0.0);
}
inline double q_of(double distance, double inverse_radius) {
  return 2.0 * distance * inverse_radius;
}

}  // namespace seiche::bench::wendland_c2_2d
