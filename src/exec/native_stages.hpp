#pragma once
/// \file
/// \brief The stages of the native backend: each one's prepared code, generated function and
/// bindings, and how it runs.
#include <string>
#include <vector>

#include "native_source.hpp"
#include "prepared_code.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche::exec {

struct NativeStage {
  PreparedCode code;  ///< what the function was generated from (stores, uniforms)
  std::string function_name;  ///< its `extern "C"` name in the library
  NativeBindings bindings;
  NativePairFunction pair = nullptr;            ///< a pair stage's function
  NativePointwiseFunction pointwise = nullptr;  ///< a pointwise stage's function
  NativePointwiseFunction hoist = nullptr;  ///< a pair stage's values of j alone (bindings.hoisted)
  std::vector<const void*> kernels;  ///< the batch functions bindings.kernels names
};

/// The registry's batch functions for the kernel calls of `bindings`.
std::vector<const void*> native_kernel_functions(const NativeBindings& bindings, int dimension);

/// Runs `stage` with its generated function into its fields (gather form, as run_pair_stage):
/// first its hoist function over every particle of the store into `hoisted` (scratch arrays the
/// pair function reads at j), then the pairs.
void run_native_pair_stage(const plan::Stage& stage, const NativeStage& native,
                           StageContext& context, std::vector<std::vector<double>>& results,
                           std::vector<std::vector<double>>& hoisted);

/// Runs a pointwise stage with its generated function, over slices of the set (as
/// run_pointwise_stage, with its thread rule).
void run_native_pointwise_stage(const plan::Stage& stage, const NativeStage& native,
                                StageContext& context);

}  // namespace seiche::exec
