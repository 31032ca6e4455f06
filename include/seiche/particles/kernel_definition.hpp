#pragma once
/// \file
/// \brief How a kernel is defined: the batch loops shared by every kernel, and the registry entry
/// a kernel file provides. A kernel is a "shape" struct with, for each dimension D in 1..3:
///   - `normalisation<D>()`: C_D such that W(r, R) = C_D / R^D * f(q), q = 2 r / R;
///   - `value<D>(q)`: f(q), zero for q >= 2;
///   - `gradient_over_q<D>(q)`: g(q) = f'(q) / q, finite at q = 0, zero for q >= 2.
/// Then dW/dr = C_D / R^D * f'(q) * 2 / R and F = (1/r) dW/dr = 4 C_D / R^(D+2) * g(q).
/// The loops below hold one division (1/R) and no branch, so GCC vectorises them at -O3.
#include <cmath>

#include "seiche/core/simd_clones.hpp"
#include "seiche/particles/kernel.hpp"
#include "seiche/particles/kernel_math.hpp"

namespace seiche::kernel_detail {

using BatchFunction = void (*)(const double* r, const double* support_radius, double* out,
                               int count);
/// A batch with one support radius for every pair (the neighbours of one particle i).
using UniformRadiusBatchFunction = void (*)(const double* r, double support_radius, double* out,
                                            int count);

/// What one kernel file contributes to the registry.
struct KernelEntry {
  KernelId id;  ///< set by the registry
  const char* name;
  const char* description;
  BatchFunction values[3];            ///< by dimension - 1
  BatchFunction gradient_factors[3];  ///< by dimension - 1
  UniformRadiusBatchFunction values_at_radius[3];
  UniformRadiusBatchFunction gradient_factors_at_radius[3];
  /// The shape's C++ text (SEICHE_KERNEL_SHAPE), for generated code to inline; null for a kernel
  /// defined without it (generated code then calls the batch functions).
  const char* shape_source = nullptr;
};

/// Defines the shape struct `Name` of a kernel file and `Name##_source`, its text as the struct
/// `Shape`: the native backend pastes it into its generated code, so the kernel is inlined there
/// with bitwise the batch loops' values (the same operations on kernel_math.hpp's helpers).
#define SEICHE_KERNEL_SHAPE(Name, ...) \
  struct Name __VA_ARGS__;            \
  constexpr const char* Name##_source = "struct Shape " #__VA_ARGS__ ";"

/// The batch loops are cloned for AVX-512F, AVX2 and the baseline (SEICHE_SIMD_CLONES,
/// seiche/core/simd_clones.hpp): 8 or 4 pairs per instruction instead of 2. The kernel files are
/// compiled with -ffp-contract=off (src/particles/CMakeLists.txt), so the AVX-512F clone fuses no
/// multiply-add and every clone gives bitwise the same values.

template <class Shape, int D>
SEICHE_SIMD_CLONES void batch_values(const double* __restrict r,
                                       const double* __restrict support_radius,
                                       double* __restrict out, int count) {
  constexpr double scale = Shape::template normalisation<D>();
  for (int k = 0; k < count; ++k) {
    const double inverse_radius = 1.0 / support_radius[k];
    const double q = 2.0 * r[k] * inverse_radius;
    out[k] = scale * power<D>(inverse_radius) * Shape::template value<D>(q);
  }
}

template <class Shape, int D>
SEICHE_SIMD_CLONES void batch_gradient_factors(const double* __restrict r,
                                                 const double* __restrict support_radius,
                                                 double* __restrict out, int count) {
  constexpr double scale = 4.0 * Shape::template normalisation<D>();
  for (int k = 0; k < count; ++k) {
    const double inverse_radius = 1.0 / support_radius[k];
    const double q = 2.0 * r[k] * inverse_radius;
    out[k] = scale * power<D + 2>(inverse_radius) * Shape::template gradient_over_q<D>(q);
  }
}

// The uniform-radius loops take the factors that depend on R alone out of the loop, keeping the
// order of the operations above ((scale * R^-D) * f(q), q = (2 r) / R): the values are bitwise
// the same as those of the loops with R[k] = R.
template <class Shape, int D>
SEICHE_SIMD_CLONES void batch_values_at_radius(const double* __restrict r, double support_radius,
                                                 double* __restrict out, int count) {
  const double inverse_radius = 1.0 / support_radius;
  const double scale = Shape::template normalisation<D>() * power<D>(inverse_radius);
  for (int k = 0; k < count; ++k) {
    const double q = 2.0 * r[k] * inverse_radius;
    out[k] = scale * Shape::template value<D>(q);
  }
}

template <class Shape, int D>
SEICHE_SIMD_CLONES void batch_gradient_factors_at_radius(const double* __restrict r,
                                                           double support_radius,
                                                           double* __restrict out, int count) {
  const double inverse_radius = 1.0 / support_radius;
  const double scale = 4.0 * Shape::template normalisation<D>() * power<D + 2>(inverse_radius);
  for (int k = 0; k < count; ++k) {
    const double q = 2.0 * r[k] * inverse_radius;
    out[k] = scale * Shape::template gradient_over_q<D>(q);
  }
}

template <class Shape>
constexpr KernelEntry make_entry(KernelId id, const char* name, const char* description,
                                 const char* shape_source = nullptr) {
  return KernelEntry{
      id,
      name,
      description,
      {&batch_values<Shape, 1>, &batch_values<Shape, 2>, &batch_values<Shape, 3>},
      {&batch_gradient_factors<Shape, 1>, &batch_gradient_factors<Shape, 2>,
       &batch_gradient_factors<Shape, 3>},
      {&batch_values_at_radius<Shape, 1>, &batch_values_at_radius<Shape, 2>,
       &batch_values_at_radius<Shape, 3>},
      {&batch_gradient_factors_at_radius<Shape, 1>, &batch_gradient_factors_at_radius<Shape, 2>,
       &batch_gradient_factors_at_radius<Shape, 3>},
      shape_source};
}

// One line per built-in kernel file (kernel_<name>.cpp); kernel_registry.cpp lists them.
KernelEntry wendland_c2_entry();
KernelEntry wendland_c4_entry();
KernelEntry cubic_spline_entry();
KernelEntry quintic_spline_entry();

/// The registry's entry of a kernel (its batch functions), e.g. for generated code to call.
const KernelEntry& kernel_entry(KernelId id);

}  // namespace seiche::kernel_detail

namespace seiche {

/// Adds a kernel defined outside the built-in files (e.g. in a test, or a user's extension) to the
/// registry and returns its id; cases then select it by its name like any other kernel. Register
/// before reading a case (e.g. at static initialisation: `const KernelId id = register_kernel(
/// kernel_detail::make_entry<MyShape>({}, "my_kernel", "..."));`). A name already registered
/// throws std::logic_error. The kernel's file should be compiled with the flags of
/// src/particles/CMakeLists.txt (-fno-trapping-math, -ffp-contract=off) to vectorise and round
/// like the others.
KernelId register_kernel(const kernel_detail::KernelEntry& kernel);

}  // namespace seiche
