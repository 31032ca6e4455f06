/// \file
/// \brief Runs a stage with its generated function (native_source.hpp). A pair stage: the same
/// targets, chunks and swap-in as the bytecode's pair passes (pair_pass.hpp), the pairs of each
/// chunk's particles in one call. A pointwise stage: the bytecode's slices and thread rule.
#include "native_stages.hpp"

#include <omp.h>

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

namespace {

std::vector<const double*> field_arrays(const NativeStage& native, StageContext& context) {
  std::vector<const double*> fields;
  for (const auto& [field, component] : native.bindings.fields)
    fields.push_back(context.store.component(context.store_field[field], component));
  return fields;
}

/// The prepared code's uniform registers: constants, and the scalars of this run (t, dt, ...).
std::vector<double> uniform_values(const NativeStage& native, const StageContext& context) {
  std::vector<double> uniform(static_cast<std::size_t>(native.code.register_count), 0.0);
  for (const auto& [reg, value] : native.code.constants) uniform[reg] = value;
  for (const auto& [reg, slot] : native.code.scalar_loads) uniform[reg] = context.scalars[slot];
  return uniform;
}

}  // namespace

void run_native_pointwise_stage(const plan::Stage& stage, const NativeStage& native,
                                StageContext& context) {
  const std::vector<const double*> fields = field_arrays(native, context);
  const std::vector<double> uniform = uniform_values(native, context);
  std::vector<double*> stores;
  for (const plan::Store& store : stage.stores)
    stores.push_back(context.store.component(context.store_field[store.field], store.component));
  const std::size_t set_begin = context.store.set_begin(stage.set);
  const std::size_t set_end = context.store.set_end(stage.set);
  const std::uint64_t* ids = context.store.ids();
#pragma omp parallel num_threads(stage_threads(native.code, context.threads, set_end - set_begin))
  {
    std::size_t begin = 0, end = 0;
    slice(set_begin, set_end, omp_get_thread_num(), omp_get_num_threads(), begin, end);
    native.pointwise(fields.data(), uniform.data(), ids, stores.data(), begin, end);
  }
}

void run_native_pair_stage(const plan::Stage& stage, const NativeStage& native,
                           StageContext& context, std::vector<std::vector<double>>& results) {
  const PairTargets targets = pair_targets(stage, native.code, context, results);
  const std::vector<const double*> fields = field_arrays(native, context);
  const std::vector<double> uniform = uniform_values(native, context);
  const NeighbourList& list = *targets.list;
  const std::uint64_t* ids = context.store.ids();
  const auto make_runner = [&] {
    return [&](std::size_t begin, std::size_t end, double* const* sums) {
      native.pair(fields.data(), uniform.data(), list.offsets.data(), list.neighbours.data(),
                      ids, sums, native.kernels.data(), begin, end);
    };
  };
  run_pair_chunks(targets, context, results, make_runner);
}

}  // namespace seiche::exec
