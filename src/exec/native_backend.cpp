/// \file
/// \brief The native backend (executor.hpp, make_native_backend): the plan's pair and pointwise
/// stages as one generated translation unit, compiled once; everything else on the bytecode
/// backend.
#include <omp.h>

#include <optional>
#include <string>
#include <unordered_map>

#include "native_compiler.hpp"
#include "native_stages.hpp"
#include "stage_runners.hpp"

namespace seiche {
namespace {

struct PreparedNative final : PreparedStage {
  const exec::NativeStage* native = nullptr;
};

class NativeBackend final : public Backend {
 public:
  using Backend::run;

  NativeBackend(std::shared_ptr<exec::NativeLibrary> library,
                std::unordered_map<const plan::Stage*, exec::NativeStage> stages)
      : library_(std::move(library)), stages_(std::move(stages)) {}

  std::unique_ptr<PreparedStage> prepare(const plan::Stage& stage,
                                         const StageContext& context) override {
    const auto native = stages_.find(&stage);
    if (native == stages_.end()) return bytecode_->prepare(stage, context);
    exec::check_stage(stage, context);
    auto prepared = std::make_unique<PreparedNative>();
    prepared->native = &native->second;
    return prepared;
  }

  void run(const plan::Stage& stage, const PreparedStage& prepared,
           StageContext& context) override {
    const auto* native = dynamic_cast<const PreparedNative*>(&prepared);
    if (native == nullptr) return bytecode_->run(stage, prepared, context);
    StageContext resolved = context;
    if (resolved.threads <= 0) resolved.threads = omp_get_max_threads();
    if (stage.kind == plan::Stage::Kind::Pair)
      exec::run_native_pair_stage(stage, *native->native, resolved, pair_results_, hoisted_);
    else
      exec::run_native_pointwise_stage(stage, *native->native, resolved);
  }
  const char* name() const override { return "native"; }

 private:
  std::shared_ptr<exec::NativeLibrary> library_;  ///< holds the functions' code
  std::unordered_map<const plan::Stage*, exec::NativeStage> stages_;
  std::unique_ptr<Backend> bytecode_ = make_bytecode_backend();
  std::vector<std::vector<double>> pair_results_;
  std::vector<std::vector<double>> hoisted_;  ///< a pair stage's values of j alone
};

bool is_native_candidate(const plan::Stage& stage) {
  return stage.kind == plan::Stage::Kind::Pair || stage.kind == plan::Stage::Kind::Pointwise;
}

/// The generated function of one stage, or nullopt (the stage stays on the bytecode).
std::optional<std::string> stage_source(const plan::Stage& stage, int dimension,
                                        const std::string& name, exec::NativeStage& native) {
  if (stage.kind == plan::Stage::Kind::Pair)
    return exec::native_pair_source(native.code, dimension, name, native.bindings);
  return exec::native_pointwise_source(native.code, name, native.bindings);
}

}  // namespace

std::unique_ptr<Backend> make_native_backend(const plan::Plan& plan, NativeBackendReport& report) {
  report = NativeBackendReport{};
  std::unordered_map<const plan::Stage*, exec::NativeStage> stages;
  std::string source = exec::native_prelude();
  for (const plan::Program* program : plan::plan_programs(plan))
    for (const plan::Stage& stage : program->stages) {
      if (!is_native_candidate(stage)) continue;
      exec::NativeStage native;
      native.code = exec::prepare_code(stage);
      const bool pair = stage.kind == plan::Stage::Kind::Pair;
      native.function_name = "seiche_stage_" + std::to_string(stages.size());
      const std::optional<std::string> text =
          stage_source(stage, plan.dimension, native.function_name, native);
      if (!text) {
        ++(pair ? report.bytecode_stages : report.bytecode_pointwise_stages);
        continue;
      }
      ++(pair ? report.native_stages : report.native_pointwise_stages);
      source += "\n" + *text;
      native.kernels = exec::native_kernel_functions(native.bindings, plan.dimension);
      stages.emplace(&stage, std::move(native));
    }
  if (report.native_stages == 0) {  // no pair stage: not worth a compile, all on the bytecode
    report.bytecode_pointwise_stages += report.native_pointwise_stages;
    report.native_pointwise_stages = 0;
    return std::make_unique<NativeBackend>(nullptr, decltype(stages){});
  }
  exec::NativeBuild build = exec::build_native_library(source);
  report.library = build.path;
  report.from_cache = build.from_cache;
  report.compile_seconds = build.compile_seconds;
  if (!build.library) {
    report.failure = build.failure;
    return nullptr;
  }
  for (auto& [stage, native] : stages) {
    void* function = build.library->symbol(native.function_name);
    if (function == nullptr) {
      report.failure = "the library " + build.path + " lacks " + native.function_name;
      return nullptr;
    }
    if (stage->kind == plan::Stage::Kind::Pair) {
      native.pair = reinterpret_cast<exec::NativePairFunction>(function);
      report.guarded_summands += native.bindings.guarded;
      if (native.bindings.hoisted > 0) {
        void* hoist = build.library->symbol(native.function_name + "_hoist");
        if (hoist == nullptr) {
          report.failure = "the library " + build.path + " lacks " + native.function_name + "_hoist";
          return nullptr;
        }
        native.hoist = reinterpret_cast<exec::NativePointwiseFunction>(hoist);
        report.hoisted_values += native.bindings.hoisted;
      }
    } else
      native.pointwise = reinterpret_cast<exec::NativePointwiseFunction>(function);
  }
  return std::make_unique<NativeBackend>(std::move(build.library), std::move(stages));
}

}  // namespace seiche
