#pragma once
/// \file
/// \brief SPH kernels: value W(r, R) and gradient factor F(r, R) = (1/r) dW/dr, so that
/// grad_i W_ij = F(r_ij, R) * (x_i - x_j). F is finite at r = 0 for every kernel here, so the
/// self pair contributes a zero gradient without a special case.
///
/// R is the support radius (W = 0 for r >= R); the smoothing length is h = R/2 and q = r/h in
/// [0, 2]. Each kernel is defined in 1, 2 and 3 dimensions, normalised so its integral is 1.
/// Kernels are selected by name through one registry (kernel_registry.cpp: one line per built-in
/// kernel, one file per kernel: kernel_<name>.cpp; register_kernel adds others). Evaluation is in batches (one call per block of pairs,
/// the switch outside the loop, the loop free of branches so that it vectorises), which is what
/// the bytecode executor needs.
///
/// The kernels (formulas, normalisations and sources in the kernel_<name>.cpp files and in
/// docs/particles.md), with t = (1 - q/2)_+:
///   wendland_c2     2D/3D t^4 (2q + 1), 1D t^3 (1.5q + 1)        Wendland 1995 (the seed's)
///   wendland_c4     2D/3D t^6 (35/12 q^2 + 3q + 1),
///                   1D t^5 (2q^2 + 2.5q + 1)                     Dehnen & Aly 2012, table 1
///   cubic_spline    (2 - q)_+^3 / 4 - (1 - q)_+^3                Monaghan & Lattanzio 1985
///   quintic_spline  (3-s)_+^5 - 6 (2-s)_+^5 + 15 (1-s)_+^5,
///                   s = 1.5 q                                    Morris, Fox & Zhu 1997
#include <string>
#include <vector>

namespace seiche {

/// The built-in kernels; kernels added with register_kernel (kernel_definition.hpp) take the ids
/// after them.
enum class KernelId : int { WendlandC2, WendlandC4, CubicSpline, QuinticSpline };

struct KernelInfo {
  KernelId id;
  std::string name;  ///< the user keyword, e.g. "wendland_c2"
  std::string description;
};

/// Every kernel, in registry order.
const std::vector<KernelInfo>& kernel_registry();
/// Looks a kernel up by its user keyword; returns false when the name is unknown.
bool find_kernel(const std::string& name, KernelId& id);
const std::string& kernel_name(KernelId id);

/// W(r, R) for one pair (dimension 1, 2 or 3).
double kernel_value(KernelId kernel, int dimension, double r, double support_radius);
/// F(r, R) = (1/r) dW/dr for one pair (finite at r = 0).
double kernel_gradient_factor(KernelId kernel, int dimension, double r, double support_radius);

/// out[k] = W(r[k], R[k]) for k < count. `out` must not overlap the inputs.
void kernel_values(KernelId kernel, int dimension, const double* r, const double* support_radius,
                   double* out, int count);
/// out[k] = F(r[k], R[k]) for k < count. `out` must not overlap the inputs.
void kernel_gradient_factors(KernelId kernel, int dimension, const double* r,
                             const double* support_radius, double* out, int count);
/// The same two batches with one support radius for the whole batch (the neighbours of one
/// particle i in gather form, W at R_i): 1/R is computed once instead of once per pair. The
/// values are bitwise those of kernel_values / kernel_gradient_factors with R[k] = R.
void kernel_values_at_radius(KernelId kernel, int dimension, const double* r, double support_radius,
                             double* out, int count);
void kernel_gradient_factors_at_radius(KernelId kernel, int dimension, const double* r,
                                       double support_radius, double* out, int count);

}  // namespace seiche
