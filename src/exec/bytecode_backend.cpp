/// \file
/// \brief The register-bytecode backend: checks and prepares each stage once (prepared_code.hpp),
/// then dispatches its runs to the stage's loop (pointwise, pair pass, reduction, scalar); keeps
/// the pair passes' result arrays between stages.
#include <omp.h>

#include "stage_runners.hpp"

namespace seiche {
namespace {

struct PreparedBytecode final : PreparedStage {
  explicit PreparedBytecode(exec::PreparedCode code) : code(std::move(code)) {}
  exec::PreparedCode code;
};

class BytecodeBackend final : public Backend {
 public:
  using Backend::run;

  std::unique_ptr<PreparedStage> prepare(const plan::Stage& stage,
                                         const StageContext& context) override {
    exec::check_stage(stage, context);
    return std::make_unique<PreparedBytecode>(exec::prepare_code(stage));
  }

  void run(const plan::Stage& stage, const PreparedStage& prepared,
           StageContext& context) override {
    const exec::PreparedCode& code = static_cast<const PreparedBytecode&>(prepared).code;
    StageContext resolved = context;
    if (resolved.threads <= 0) resolved.threads = omp_get_max_threads();
    switch (stage.kind) {
      case plan::Stage::Kind::Pointwise:
        exec::run_pointwise_stage(stage, code, resolved);
        break;
      case plan::Stage::Kind::Pair:
        exec::run_pair_stage(stage, code, resolved, pair_results_);
        break;
      case plan::Stage::Kind::Reduction:
        exec::run_reduction_stage(stage, code, resolved);
        break;
      case plan::Stage::Kind::Scalar:
        exec::run_scalar_stage(stage, resolved);
        break;
    }
  }
  const char* name() const override { return "bytecode"; }

 private:
  std::vector<std::vector<double>> pair_results_;  ///< reused: no allocation per step
};

}  // namespace

std::unique_ptr<Backend> make_bytecode_backend() {
  return std::make_unique<BytecodeBackend>();
}

}  // namespace seiche
