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

/// The arrays of the bindings: fields of the store, and the `hoisted` arrays.
std::vector<const double*> field_arrays(const NativeStage& native, StageContext& context,
                                        const std::vector<std::vector<double>>* hoisted = nullptr) {
  std::vector<const double*> fields;
  for (const auto& [field, component] : native.bindings.fields)
    fields.push_back(field == kHoistedField
                         ? hoisted->at(static_cast<std::size_t>(component)).data()
                         : context.store.component(context.store_field[field], component));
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

namespace {

/// The stage's values of j alone at every particle of the store (real and ghost) into `hoisted`.
void run_hoist(const NativeStage& native, StageContext& context,
               const std::vector<const double*>& fields, const std::vector<double>& uniform,
               std::vector<std::vector<double>>& hoisted) {
  const std::size_t count = context.store.size();
  std::vector<double*> arrays;
  for (std::vector<double>& array : hoisted) arrays.push_back(array.data());
  const std::uint64_t* ids = context.store.ids();
#pragma omp parallel num_threads(stage_threads(native.code, context.threads, count))
  {
    std::size_t begin = 0, end = 0;
    slice(0, count, omp_get_thread_num(), omp_get_num_threads(), begin, end);
    native.hoist(fields.data(), uniform.data(), ids, arrays.data(), begin, end);
  }
}

}  // namespace

void run_native_pair_stage(const plan::Stage& stage, const NativeStage& native,
                           StageContext& context, std::vector<std::vector<double>>& results,
                           std::vector<std::vector<double>>& hoisted) {
  const PairTargets targets = pair_targets(stage, native.code, context, results);
  hoisted.resize(static_cast<std::size_t>(native.bindings.hoisted));
  for (std::vector<double>& array : hoisted) array.resize(context.store.size());
  const std::vector<const double*> fields = field_arrays(native, context, &hoisted);
  const std::vector<double> uniform = uniform_values(native, context);
  if (native.hoist != nullptr) run_hoist(native, context, fields, uniform, hoisted);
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
