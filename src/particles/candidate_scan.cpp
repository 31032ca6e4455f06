/// \file
/// \brief The candidate selection of the neighbour-list build, scalar and AVX-512
/// (candidate_scan.hpp). Compiled with -ffp-contract=off (src/particles/CMakeLists.txt).
#include "candidate_scan.hpp"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define SEICHE_HAVE_AVX512_SCAN 1
#endif

namespace seiche::candidate_scan {
namespace {

template <int D>
std::size_t select_scalar(const double* point, double radius, double skin,
                          const SortedPoints& points, std::uint32_t begin, std::uint32_t end,
                          std::uint32_t* out, std::uint32_t& previous, bool& ordered) {
  const double reach_i = radius + skin;
  std::size_t found = 0;
  bool increasing = true;
  for (std::uint32_t k = begin; k < end; ++k) {
    const double dx = point[0] - points.coordinates[0][k];
    double squared = dx * dx;
    if constexpr (D >= 2) {
      const double dy = point[1] - points.coordinates[1][k];
      squared += dy * dy;
    }
    if constexpr (D == 3) {
      const double dz = point[2] - points.coordinates[2][k];
      squared += dz * dz;
    }
    const double reach_j = points.radii[k] + skin;
    const double reach = reach_i > reach_j ? reach_i : reach_j;
    // Branch-free: always store, advance only when selected.
    const std::uint32_t index = points.index[k];
    increasing = increasing && index >= previous;
    previous = index;
    out[found] = index;
    found += squared < reach * reach ? 1 : 0;
  }
  ordered = ordered && increasing;
  return found;
}

template <int D>
std::size_t filter_scalar(const double* point, double radius, const double* const* coordinates,
                          const double* radii, const std::uint32_t* first,
                          const std::uint32_t* last, std::uint32_t* out) {
  std::size_t found = 0;
  for (const std::uint32_t* k = first; k < last; ++k) {
    const std::uint32_t j = *k;
    const double squared = squared_distance_to<D>(point, coordinates, j);
    const double reach = radius > radii[j] ? radius : radii[j];  // within_support
    out[found] = j;
    found += squared < reach * reach ? 1 : 0;
  }
  return found;
}

#ifdef SEICHE_HAVE_AVX512_SCAN
/// 8 candidates per step; the last step loads under a mask (nothing read past `end`). The
/// operations are those of select_scalar, lane by lane: vsubpd, vmulpd, vaddpd, vmaxpd (which
/// returns its first operand when it is greater, else the second: reach_i > reach_j ? reach_i :
/// reach_j, NaN included) and an ordered less-than (false for NaN, as `<`).
template <int D>
__attribute__((target("avx512f,avx512vl"))) std::size_t select_avx512(
    const double* point, double radius, double skin, const SortedPoints& points,
    std::uint32_t begin, std::uint32_t end, std::uint32_t* out, std::uint32_t& previous,
    bool& ordered) {
  const __m512d px = _mm512_set1_pd(point[0]);
  const __m512d py = _mm512_set1_pd(D >= 2 ? point[1] : 0.0);
  const __m512d pz = _mm512_set1_pd(D == 3 ? point[2] : 0.0);
  const __m512d reach_i = _mm512_set1_pd(radius + skin);
  const __m512d skin_lanes = _mm512_set1_pd(skin);
  std::size_t found = 0;
  // Order check in registers: each lane against the lane before it (lane 0 against the last
  // index of the step before), so the row need not be read back (and the reads would wait for
  // the overlapping stores below).
  __m256i last = _mm256_set1_epi32(static_cast<int>(previous));
  __mmask8 increasing = 0xff;
  for (std::uint32_t k = begin; k < end; k += 8) {
    const unsigned remaining = end - k;
    const __mmask8 lanes = remaining >= 8 ? __mmask8(0xff) : __mmask8((1u << remaining) - 1u);
    const __m512d dx = _mm512_sub_pd(px, _mm512_maskz_loadu_pd(lanes, points.coordinates[0] + k));
    __m512d squared = _mm512_mul_pd(dx, dx);
    if constexpr (D >= 2) {
      const __m512d dy = _mm512_sub_pd(py, _mm512_maskz_loadu_pd(lanes, points.coordinates[1] + k));
      squared = _mm512_add_pd(squared, _mm512_mul_pd(dy, dy));
    }
    if constexpr (D == 3) {
      const __m512d dz = _mm512_sub_pd(pz, _mm512_maskz_loadu_pd(lanes, points.coordinates[2] + k));
      squared = _mm512_add_pd(squared, _mm512_mul_pd(dz, dz));
    }
    const __m512d reach_j =
        _mm512_add_pd(_mm512_maskz_loadu_pd(lanes, points.radii + k), skin_lanes);
    // (the zero-masking form: the plain one trips a GCC 12 false "maybe uninitialized")
    const __m512d reach = _mm512_maskz_max_pd(__mmask8(0xff), reach_i, reach_j);
    const __mmask8 selected =
        _mm512_mask_cmp_pd_mask(lanes, squared, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
    const __m256i index = _mm256_maskz_loadu_epi32(lanes, points.index + k);
    const __m256i before = _mm256_alignr_epi32(index, last, 7);  // last[7], index[0..6]
    increasing &= _mm256_mask_cmpge_epu32_mask(lanes, index, before) | __mmask8(~lanes);
    last = index;
    // Pack the selected indices to the front of a register, store all 8 (the row has slack).
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + found),
                        _mm256_maskz_compress_epi32(selected, index));
    found += static_cast<std::size_t>(__builtin_popcount(selected));
  }
  if (end > begin) previous = points.index[end - 1];
  ordered = ordered && increasing == 0xff;
  return found;
}

/// values[index[l]] in the lanes of `lanes`, 0 in the others.
__attribute__((target("avx512f,avx512vl"))) inline __m512d gathered(const double* values,
                                                                    __m256i index,
                                                                    __mmask8 lanes) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), lanes, index, values, 8);
}

/// The candidate filter, 8 candidates per step: the same operations as filter_scalar, lane by
/// lane (see select_avx512), with the positions and radii gathered at the candidates' indices.
template <int D>
__attribute__((target("avx512f,avx512vl"))) std::size_t filter_avx512(
    const double* point, double radius, const double* const* coordinates, const double* radii,
    const std::uint32_t* first, const std::uint32_t* last, std::uint32_t* out) {
  const __m512d px = _mm512_set1_pd(point[0]);
  const __m512d py = _mm512_set1_pd(D >= 2 ? point[1] : 0.0);
  const __m512d pz = _mm512_set1_pd(D == 3 ? point[2] : 0.0);
  const __m512d radius_i = _mm512_set1_pd(radius);
  std::size_t found = 0;
  for (const std::uint32_t* k = first; k < last; k += 8) {
    const auto remaining = static_cast<unsigned>(last - k);
    const __mmask8 lanes = remaining >= 8 ? __mmask8(0xff) : __mmask8((1u << remaining) - 1u);
    const __m256i index = _mm256_maskz_loadu_epi32(lanes, k);
    const __m512d dx = _mm512_sub_pd(px, gathered(coordinates[0], index, lanes));
    __m512d squared = _mm512_mul_pd(dx, dx);
    if constexpr (D >= 2) {
      const __m512d dy = _mm512_sub_pd(py, gathered(coordinates[1], index, lanes));
      squared = _mm512_add_pd(squared, _mm512_mul_pd(dy, dy));
    }
    if constexpr (D == 3) {
      const __m512d dz = _mm512_sub_pd(pz, gathered(coordinates[2], index, lanes));
      squared = _mm512_add_pd(squared, _mm512_mul_pd(dz, dz));
    }
    const __m512d reach = _mm512_maskz_max_pd(__mmask8(0xff), radius_i, gathered(radii, index, lanes));
    const __mmask8 selected =
        _mm512_mask_cmp_pd_mask(lanes, squared, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + found),
                        _mm256_maskz_compress_epi32(selected, index));
    found += static_cast<std::size_t>(__builtin_popcount(selected));
  }
  return found;
}

bool cpu_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
}
#endif

}  // namespace

namespace {

/// The instance of dimension 1, 2 or 3.
template <typename Function>
Function by_dimension(int dimension, Function one, Function two, Function three) {
  return dimension == 1 ? one : dimension == 2 ? two : three;
}

/// Whether this CPU runs the AVX-512 loops (asked once).
bool use_avx512() {
#ifdef SEICHE_HAVE_AVX512_SCAN
  static const bool avx512 = cpu_has_avx512();
  return avx512;
#else
  return false;
#endif
}

}  // namespace

SelectFunction scalar_select_function(int dimension) {
  return by_dimension(dimension, &select_scalar<1>, &select_scalar<2>, &select_scalar<3>);
}

SelectFunction select_function(int dimension) {
#ifdef SEICHE_HAVE_AVX512_SCAN
  if (use_avx512())
    return by_dimension(dimension, &select_avx512<1>, &select_avx512<2>, &select_avx512<3>);
#endif
  return scalar_select_function(dimension);
}

FilterFunction scalar_filter_function(int dimension) {
  return by_dimension(dimension, &filter_scalar<1>, &filter_scalar<2>, &filter_scalar<3>);
}

FilterFunction filter_function(int dimension) {
#ifdef SEICHE_HAVE_AVX512_SCAN
  if (use_avx512())
    return by_dimension(dimension, &filter_avx512<1>, &filter_avx512<2>, &filter_avx512<3>);
#endif
  return scalar_filter_function(dimension);
}

}  // namespace seiche::candidate_scan
