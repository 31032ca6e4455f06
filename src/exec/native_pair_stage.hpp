#pragma once
/// \file
/// \brief A pair stage of the native backend: its prepared code, generated function and bindings.
#include <vector>

#include "native_source.hpp"
#include "prepared_code.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche::exec {

struct NativePairStage {
  PreparedCode code;  ///< what the function was generated from (stores, uniforms)
  NativeBindings bindings;
  NativePairFunction function = nullptr;
  std::vector<const void*> kernels;  ///< the batch functions bindings.kernels names
};

/// The registry's batch functions for the kernel calls of `bindings`.
std::vector<const void*> native_kernel_functions(const NativeBindings& bindings, int dimension);

/// Runs `stage` with its generated function into its fields (gather form, as run_pair_stage).
void run_native_pair_stage(const plan::Stage& stage, const NativePairStage& native,
                           StageContext& context, std::vector<std::vector<double>>& results);

}  // namespace seiche::exec
