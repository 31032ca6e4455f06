#pragma once
/// \file
/// \brief The two helpers every kernel shape is written with (kernel_definition.hpp). Only
/// <cmath>: the native backend pastes this file into its generated code, where the shapes are
/// inlined (src/exec/native_source.hpp).
#include <cmath>

namespace seiche::kernel_detail {

/// x^P by repeated multiplication, unrolled at compile time (a loop here would stop the batch
/// loops from vectorising).
template <int P>
inline double power(double x) {
  if constexpr (P == 0)
    return 1.0;
  else
    return x * power<P - 1>(x);
}

/// x if x > 0, else 0 (the "+" in (1 - q/2)_+), written as (x + |x|) / 2, which is exact in
/// floating point and keeps the loops branch-free: with max(x, 0) GCC 12 turns max(x, 0)^3 into a
/// branch and then does not vectorise the loop.
inline double positive_part(double x) {
  return 0.5 * (x + std::abs(x));
}

}  // namespace seiche::kernel_detail
