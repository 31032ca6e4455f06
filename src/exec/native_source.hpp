#pragma once
/// \file
/// \brief The native backend's code generator: a pair stage's prepared bytecode written out as one
/// C++ function (native_backend.cpp compiles it with the system compiler and loads it).
///
/// The function does, particle by particle, what the bytecode's block loops do: the same
/// operations on the same operands in the same order (the values are bitwise those of the
/// bytecode; the compiler runs with -ffp-contract=off), each store summed over j in list order.
/// What differs is where the values live: a pair's values stay in CPU registers through one loop
/// over a particle's neighbours (vectorised by the compiler, `omp simd`), instead of one pass over
/// a block of memory per instruction. A kernel is inlined from its shape's source text
/// (SEICHE_KERNEL_SHAPE, kernel_definition.hpp), with the batch loop's operations; a kernel
/// registered without one is called through its batch function, which cuts the loop there: a
/// value that crosses a cut is kept in an array of the chunk's lanes.
/// A costly value of the neighbour j alone is computed once per particle before the pass (the
/// hoist) and read from its array, instead of once per pair: the same operations on the same
/// operands, so the same bits.
///
/// The generated function's signature (NativePairFunction):
///   void f(const double* const* field,     // the arrays NativeBindings::fields names
///          const double* uniform,          // uniform[reg]: the prepared code's uniform registers
///          const std::uint64_t* offsets,   // the CSR neighbour list
///          const std::uint32_t* neighbours,
///          const std::uint64_t* ids,       // stable particle ids (LoadId)
///          double* const* sums,            // sums[s][i]: store s of particle i
///          const void* const* kernels,     // NativeBindings::kernels' batch functions
///          std::size_t begin, std::size_t end)   // particles [begin, end)
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "prepared_code.hpp"
#include "seiche/particles/kernel.hpp"

namespace seiche::exec {

using NativePairFunction = void (*)(const double* const* field, const double* uniform,
                                    const std::uint64_t* offsets, const std::uint32_t* neighbours,
                                    const std::uint64_t* ids, double* const* sums,
                                    const void* const* kernels, std::size_t begin,
                                    std::size_t end);

/// The plan field of a binding that is a hoisted value's array (its component: the array's
/// index), not a field of the store.
constexpr int kHoistedField = -1;

/// What a generated function reads, in the order of its argument arrays.
struct NativeBindings {
  /// field[k]: (plan field, component), or (kHoistedField, m): hoisted array m.
  std::vector<std::pair<int, int>> fields;
  /// A pair stage's values of j alone computed once per particle by <name>_hoist (a
  /// NativePointwiseFunction writing array m to stores[m][j]) over the whole store.
  int hoisted = 0;
  /// Stored values `c ? a : b` computed as b in every lane and as the select only where c holds.
  int guarded = 0;
  struct KernelCall {
    KernelId kernel = KernelId::WendlandC2;
    bool gradient = false;   ///< KernelGradientFactor, else KernelValue
    bool at_radius = false;  ///< one radius per particle i, else one per pair
  };
  std::vector<KernelCall> kernels;  ///< kernels[k]
};

/// The C++ source of `function_name` for a pair stage and its prepared code, or nullopt when the
/// stage uses what the generator does not write (a data function call); the bytecode runs it
/// then. Fills `bindings`. With bindings.hoisted > 0 the source also defines
/// `function_name`_hoist, which must run over every particle before the pair function.
std::optional<std::string> native_pair_source(const PreparedCode& prepared, int dimension,
                                              const std::string& function_name,
                                              NativeBindings& bindings);

using NativePointwiseFunction = void (*)(const double* const* field, const double* uniform,
                                         const std::uint64_t* ids, double* const* stores,
                                         std::size_t begin, std::size_t end);

/// The C++ source of `function_name` for a pointwise stage (a loop over the particles
/// [begin, end), each store s written to stores[s][i]), or nullopt when it calls a data
/// function. Fills `bindings.fields`.
std::optional<std::string> native_pointwise_source(const PreparedCode& prepared,
                                                   const std::string& function_name,
                                                   NativeBindings& bindings);

/// The text every generated translation unit starts with: includes and Seiche's scalar functions
/// (seiche/expr/scalar_functions.hpp, the same definitions the bytecode calls).
const std::string& native_prelude();

}  // namespace seiche::exec
