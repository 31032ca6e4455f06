/// \file
/// \brief Runs a pair stage with its generated function (native_source.hpp): the same targets,
/// chunks and swap-in as the bytecode's pair passes (pair_pass.hpp), the pairs of each chunk's
/// particles in one call.
#include "native_pair_stage.hpp"

#include "pair_pass.hpp"
#include "seiche/particles/kernel_definition.hpp"

namespace seiche::exec {

std::vector<const void*> native_kernel_functions(const NativeBindings& bindings, int dimension) {
  std::vector<const void*> functions;
  for (const NativeBindings::KernelCall& call : bindings.kernels) {
    const kernel_detail::KernelEntry& entry = kernel_detail::kernel_entry(call.kernel);
    const int d = dimension - 1;
    if (call.at_radius)
      functions.push_back(reinterpret_cast<const void*>(
          call.gradient ? entry.gradient_factors_at_radius[d] : entry.values_at_radius[d]));
    else
      functions.push_back(reinterpret_cast<const void*>(call.gradient ? entry.gradient_factors[d]
                                                                      : entry.values[d]));
  }
  return functions;
}

void run_native_pair_stage(const plan::Stage& stage, const NativePairStage& native,
                           StageContext& context, std::vector<std::vector<double>>& results) {
  const PairTargets targets = pair_targets(stage, native.code, context, results);
  std::vector<const double*> fields;
  for (const auto& [field, component] : native.bindings.fields)
    fields.push_back(context.store.component(context.store_field[field], component));
  std::vector<double> uniform(static_cast<std::size_t>(native.code.register_count), 0.0);
  for (const auto& [reg, value] : native.code.constants) uniform[reg] = value;
  for (const auto& [reg, slot] : native.code.scalar_loads) uniform[reg] = context.scalars[slot];
  const NeighbourList& list = *targets.list;
  const std::uint64_t* ids = context.store.ids();
  const auto make_runner = [&] {
    return [&](std::size_t begin, std::size_t end, double* const* sums) {
      native.function(fields.data(), uniform.data(), list.offsets.data(), list.neighbours.data(),
                      ids, sums, native.kernels.data(), begin, end);
    };
  };
  run_pair_chunks(targets, context, results, make_runner);
}

}  // namespace seiche::exec
