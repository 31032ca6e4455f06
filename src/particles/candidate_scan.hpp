#pragma once
/// \file
/// \brief (internal) The inner loops of the neighbour-list build and of the candidate filter.
/// The build: from a run of points contiguous in cell order, select those within reach of one
/// point i, i.e. with
///   dx*dx + dy*dy + dz*dz < max(R_i + skin, R_j + skin)^2
/// (summed in that order, dx = x_i - x_j: the rule of `within_support`, widened by the skin).
///
/// Two implementations with bitwise the same result: a scalar loop, and an AVX-512 loop (8
/// candidates per instruction, the selected indices packed with a compress) that the CPU runs
/// when it has AVX-512F and VL (chosen once at run time: the binary still runs everywhere,
/// architecture.md). Both do the same IEEE operations in the same order; the file is compiled
/// with -ffp-contract=off, so no multiply-add is fused in either (a fused dx*dx + dy*dy would
/// round differently and move pairs across the boundary).
#include <cstddef>
#include <cstdint>

namespace seiche::candidate_scan {

/// The squared distance of `point` to point k of `coordinates`, summed axis by axis in this
/// order: the operations of the selection and the filter, so the list build and the candidate
/// filter round alike (their files are compiled with -ffp-contract=off).
template <int D, typename Coordinates>
inline double squared_distance_to(const double* point, const Coordinates& coordinates,
                                  std::size_t k) {
  const double dx = point[0] - coordinates[0][k];
  double squared = dx * dx;
  if constexpr (D >= 2) {
    const double dy = point[1] - coordinates[1][k];
    squared += dy * dy;
  }
  if constexpr (D == 3) {
    const double dz = point[2] - coordinates[2][k];
    squared += dz * dz;
  }
  return squared;
}

/// Points in cell order: coordinates[a][k], radii[k], and index[k] (the store index of point k).
struct SortedPoints {
  const double* coordinates[3] = {nullptr, nullptr, nullptr};
  const double* radii = nullptr;
  const std::uint32_t* index = nullptr;
};

/// Entries the selection may write past the selected ones (it stores whole vectors): `out`
/// needs room for (end - begin) + row_slack entries.
constexpr std::size_t row_slack = 8;

/// Appends to `out` index[k] of every k in [begin, end) within reach of `point` (radius
/// `radius`), in increasing k; returns how many. Also tells whether the row comes out sorted by
/// index without reading it back: clears `ordered` unless index[begin] >= previous and index[k]
/// increases over the run, then sets `previous` to index[end - 1] (indices are distinct, so a
/// caller that starts a row with previous = 0, ordered = true and passes its runs in turn knows
/// the row is sorted when `ordered` is still set).
using SelectFunction = std::size_t (*)(const double* point, double radius, double skin,
                                       const SortedPoints& points, std::uint32_t begin,
                                       std::uint32_t end, std::uint32_t* out,
                                       std::uint32_t& previous, bool& ordered);

/// The fastest implementation this CPU runs, for dimension 1, 2 or 3.
SelectFunction select_function(int dimension);
/// The scalar implementation (for tests: it must equal select_function's, bitwise).
SelectFunction scalar_select_function(int dimension);

/// The candidate filter of a refinement (neighbour_search.hpp, the skin): appends to `out` every
/// j of [first, last) (store indices) within support of `point` (radius `radius`) now, i.e.
/// within_support(dx*dx + dy*dy + dz*dz, radius, radii[j]) with dx = point[0] -
/// coordinates[0][j] (summed in that order), in order; returns how many. `out` needs room for
/// (last - first) + row_slack entries.
using FilterFunction = std::size_t (*)(const double* point, double radius,
                                       const double* const* coordinates, const double* radii,
                                       const std::uint32_t* first, const std::uint32_t* last,
                                       std::uint32_t* out);

/// The fastest implementation this CPU runs (AVX-512: 8 candidates per step, their positions and
/// radii gathered), for dimension 1, 2 or 3.
FilterFunction filter_function(int dimension);
/// The scalar implementation (for tests: it must equal filter_function's, bitwise).
FilterFunction scalar_filter_function(int dimension);

}  // namespace seiche::candidate_scan
